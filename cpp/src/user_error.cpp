#include "crutchgait/user_error.hpp"

namespace crutchgait {

namespace {

std::string joinedMessage(const std::string& file, const std::string& key, const std::string& rest) {
  std::string out;
  for (const std::string* part : {&file, &key})
    if (!part->empty()) out += *part + ": ";
  return out + rest;
}

}  // namespace

UserError::UserError(std::string file, std::string key, std::string value, std::string expected,
                     std::string text, bool is_problem)
    : std::runtime_error(text),
      file_(std::move(file)),
      key_(std::move(key)),
      value_(std::move(value)),
      expected_(std::move(expected)),
      is_problem_(is_problem) {}

UserError::UserError(std::string file, std::string key, std::string value, std::string expected)
    : UserError(
          file, key, value, expected,
          joinedMessage(file, key,
                        (value.empty() ? std::string() : "value " + value + ": ") + "expected " + expected),
          false) {}

UserError UserError::problem(std::string file, std::string key, const std::string& problem) {
  const std::string text = joinedMessage(file, key, problem);
  return UserError(std::move(file), std::move(key), "", problem, text, true);
}

UserError UserError::relabeled(std::string file, std::string key) const {
  return is_problem_ ? problem(std::move(file), std::move(key), expected_)
                     : UserError(std::move(file), std::move(key), value_, expected_);
}

}  // namespace crutchgait
