// Reading a file the user named (a configuration, a model, an MTG set, a motion, a result's table): only a
// regular file of a plausible size is read, so a folder, a FIFO or a device given by mistake is a clear
// UserError at once instead of an empty file, a hang or a read until memory runs out.
#pragma once

#include <cstdint>
#include <string>

namespace crutchgait {

/// Sizes above which a file of each kind is refused: configurations, model and MTG files are kilobytes;
/// tables grow with the mesh (a 2000-interval, degree-10 result's tables are tens of megabytes).
inline constexpr std::uintmax_t kSmallFileLimit = 16u << 20;    // 16 MiB
inline constexpr std::uintmax_t kTableFileLimit = 1024u << 20;  // 1 GiB

/// The whole content of `path`. A UserError naming the file when it is missing or unreadable, is not a
/// regular file (a folder, a FIFO, a device, a socket: checked before opening it), or is larger than
/// `max_bytes`; `what` names the kind of file in the message ("configuration file").
std::string readUserFile(const std::string& path, const std::string& what, std::uintmax_t max_bytes);

}  // namespace crutchgait
