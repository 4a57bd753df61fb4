// Merging TOML tables key by key: what the --set assignments and a patient file share.
#pragma once

#include <toml++/toml.h>

namespace crutchgait::run {

/// `from`'s keys set into `into`: tables merged key by key, any other value replaced.
inline void mergeTomlInto(toml::table& into, const toml::table& from) {
  for (const auto& [key, node] : from) {
    toml::table* inner = into[key].as_table();
    if (inner && node.is_table())
      mergeTomlInto(*inner, *node.as_table());
    else
      into.insert_or_assign(key, node);
  }
}

}  // namespace crutchgait::run
