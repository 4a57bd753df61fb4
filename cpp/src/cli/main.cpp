// crutchgait-solve: the standalone command-line program (no Python needed at run time).
#include <cstring>
#include <iostream>
#include <string>

namespace {

void printUsage() {
  std::cout << "usage: crutchgait-solve --version\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc >= 2 && std::strcmp(argv[1], "--version") == 0) {
    std::cout << "crutchgait-solve " << CRUTCHGAIT_VERSION << "\n";
    return 0;
  }
  printUsage();
  return argc >= 2 && std::strcmp(argv[1], "--help") == 0 ? 0 : 2;
}
