// The one error type for user mistakes: its fields and the text of both constructors.
#include <doctest/doctest.h>

#include <stdexcept>
#include <string>

#include "crutchgait/user_error.hpp"

using crutchgait::UserError;

TEST_CASE("a mistaken value names the file, the key, the value and what was expected") {
  const UserError e("run.toml", "gait.speed", "0.0", "a number in [0.05, 3.0]");
  CHECK(e.file() == "run.toml");
  CHECK(e.key() == "gait.speed");
  CHECK(e.value() == "0.0");
  CHECK(e.expected() == "a number in [0.05, 3.0]");
  CHECK(std::string(e.what()) == "run.toml: gait.speed: value 0.0: expected a number in [0.05, 3.0]");
}

TEST_CASE("empty parts are left out of the text") {
  CHECK(std::string(UserError("", "linear_solver", "'wsmp'", "mumps").what()) ==
        "linear_solver: value 'wsmp': expected mumps");
  CHECK(std::string(UserError("m.toml", "", "", "a table").what()) == "m.toml: expected a table");
}

TEST_CASE("a problem that is not about one value keeps the problem as its text and its expectation") {
  const UserError e =
      UserError::problem("run.toml", "gait.strid", "unknown key (did you mean 'gait.stride'?)");
  CHECK(e.file() == "run.toml");
  CHECK(e.key() == "gait.strid");
  CHECK(e.value().empty());
  CHECK(e.expected() == "unknown key (did you mean 'gait.stride'?)");
  CHECK(std::string(e.what()) == "run.toml: gait.strid: unknown key (did you mean 'gait.stride'?)");
  CHECK(std::string(UserError::problem("", "", "no configuration given").what()) == "no configuration given");
}

TEST_CASE("it is caught as a std::runtime_error by code that knows no more") {
  CHECK_THROWS_AS(throw UserError("f", "k", "v", "e"), std::runtime_error);
}

TEST_CASE("relabeled keeps the form of the mistake and names the caller's file and key") {
  const UserError value =
      UserError("", "mu_init", "nan", "a finite number").relabeled("run.toml", "solver.ipopt.mu_init");
  CHECK(std::string(value.what()) == "run.toml: solver.ipopt.mu_init: value nan: expected a finite number");
  CHECK(value.value() == "nan");
  // A problem in words stays one, even when its words end like an expectation.
  const UserError problem = UserError::problem("", "ipopt options", "Ipopt failed: expected x")
                                .relabeled("run.toml", "solver.ipopt");
  CHECK(std::string(problem.what()) == "run.toml: solver.ipopt: Ipopt failed: expected x");
  CHECK(problem.expected() == "Ipopt failed: expected x");
  CHECK(problem.value().empty());
}
