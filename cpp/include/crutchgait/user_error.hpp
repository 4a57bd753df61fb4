// The one error type for every mistake a user can make: in a configuration, a referenced file, an option or
// an environment variable. Every layer throws it, so the command-line programs and Python report each one
// the same way: one line naming the file, the key, the value and what was expected (exit code 2).
#pragma once

#include <stdexcept>
#include <string>

namespace crutchgait {

class UserError : public std::runtime_error {
 public:
  /// what() reads "<file>: <key>: value <value>: expected <expected>", leaving out the empty parts
  /// ("value ..." only when `value` is given).
  UserError(std::string file, std::string key, std::string value, std::string expected);
  /// A mistake that is not about one value: what() reads "<file>: <key>: <problem>".
  static UserError problem(std::string file, std::string key, const std::string& problem);

  const std::string& file() const { return file_; }
  const std::string& key() const { return key_; }
  const std::string& value() const { return value_; }
  const std::string& expected() const { return expected_; }
  /// The same mistake, in the same form, said of another file and key: a layer that knows where a value
  /// came from (a configuration key) names it instead of the lower layer's name.
  UserError relabeled(std::string file, std::string key) const;

 private:
  UserError(std::string file, std::string key, std::string value, std::string expected, std::string text,
            bool is_problem);
  std::string file_, key_, value_, expected_;
  bool is_problem_ = false;  ///< made by problem(): expected_ is the problem in words
};

}  // namespace crutchgait
