#include "single_threaded_blas.hpp"

#include <dlfcn.h>

#include <initializer_list>

namespace crutchgait::nlp {

void useSingleThreadedBlas() {
  using SetThreads = void (*)(int);
  for (const char* symbol : {"openblas_set_num_threads", "goto_set_num_threads"})
    if (auto set = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, symbol))) {
      set(1);
      return;
    }
}

}  // namespace crutchgait::nlp
