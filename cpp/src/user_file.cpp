#include "crutchgait/user_file.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "crutchgait/user_error.hpp"

namespace crutchgait {

namespace fs = std::filesystem;

namespace {

/// "a folder", "a FIFO", ... for a file that is no regular file.
std::string kindOf(const fs::file_status& status) {
  switch (status.type()) {
    case fs::file_type::directory:
      return "a folder";
    case fs::file_type::fifo:
      return "a FIFO";
    case fs::file_type::character:
    case fs::file_type::block:
      return "a device";
    case fs::file_type::socket:
      return "a socket";
    default:
      return "not a regular file";
  }
}

}  // namespace

std::string readUserFile(const std::string& path, const std::string& what, std::uintmax_t max_bytes) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (!fs::exists(status)) throw UserError::problem(path, "", "cannot read the " + what + " (no such file)");
  if (!fs::is_regular_file(status))
    throw UserError::problem(path, "", "is " + kindOf(status) + ", expected a " + what);
  const std::uintmax_t size = fs::file_size(path, ec);
  if (!ec && size > max_bytes)
    throw UserError::problem(path, "",
                             "is " + std::to_string(size) + " bytes, expected a " + what + " of at most " +
                                 std::to_string(max_bytes) + " bytes");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UserError::problem(path, "", "cannot read the " + what + " (not readable)");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace crutchgait
