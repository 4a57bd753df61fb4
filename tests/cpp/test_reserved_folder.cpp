// Claiming a result folder before a run: never another run's folder, --overwrite empties the earlier
// result, and every unusable name is a UserError before any work.
#include <doctest/doctest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "crutchgait/run/reserved_folder.hpp"
#include "crutchgait/testing/scratch_path.hpp"
#include "crutchgait/user_error.hpp"

namespace fs = std::filesystem;
using crutchgait::UserError;
using crutchgait::run::kReservationFile;
using crutchgait::run::ReservedFolder;

namespace {

/// An empty scratch folder, removed with its numbered siblings when the test ends.
struct Scratch {
  fs::path root = crutchgait::testing::scratchPath("crutchgait_test_reserved_folder");
  Scratch() {
    fs::remove_all(root);
    fs::create_directories(root);
  }
  ~Scratch() {
    std::error_code ec;
    fs::permissions(root, fs::perms::owner_all, fs::perm_options::add, ec);
    fs::remove_all(root, ec);
  }
};

void touch(const fs::path& p) {
  std::ofstream(p) << "x";
}

std::set<std::string> entries(const fs::path& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.insert(e.path().filename().string());
  return out;
}

/// The message of the UserError that reserving `requested` throws ("" when it throws none).
std::string reservationError(const std::string& requested, bool overwrite) {
  try {
    ReservedFolder folder(requested, overwrite, "", "-o");
  } catch (const UserError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("a missing or empty folder is claimed as it is; the claim ends with the run") {
  Scratch s;
  const fs::path run = s.root / "a" / "b" / "run";
  {
    const ReservedFolder folder((run.string() + "//"), false, "", "-o");
    CHECK(folder.path() == run.string());
    CHECK(folder.note().empty());
    CHECK(entries(run) == std::set<std::string>{kReservationFile});
  }
  CHECK_FALSE(fs::exists(run));  // nothing written: the folder the claim created is gone again
  fs::create_directories(run);
  {
    const ReservedFolder folder(run.string(), false, "", "-o");
    CHECK(folder.path() == run.string());
    touch(run / "result.json");
  }
  CHECK(entries(run) == std::set<std::string>{"result.json"});  // written: kept, the claim removed
}

TEST_CASE("a folder with files, or one another run claimed, gives the next numbered sibling, saying so") {
  Scratch s;
  const fs::path run = s.root / "run";
  fs::create_directories(run);
  touch(run / "result.json");
  const ReservedFolder second(run.string(), false, "", "-o");
  CHECK(second.path() == run.string() + "-2");
  CHECK(second.note() == "'" + run.string() + "' is not empty; the result goes to '" + run.string() + "-2'");
  const ReservedFolder third(run.string(), false, "", "-o");  // -2 is claimed but still empty
  CHECK(third.path() == run.string() + "-3");
  const ReservedFolder first((s.root / "new").string(), false, "", "-o");
  const ReservedFolder racer((s.root / "new").string(), false, "", "-o");
  CHECK(racer.path() == (s.root / "new-2").string());
  CHECK(racer.note().find("is being written by another run") != std::string::npos);
}

TEST_CASE("--overwrite empties the earlier result folder of every file") {
  Scratch s;
  const fs::path run = s.root / "run";
  fs::create_directories(run / "plots");
  for (const char* name : {"result.json", "activations.sto", "activations.csv", "plots/grf.png"})
    touch(run / name);
  {
    const ReservedFolder folder(run.string(), true, "", "-o");
    CHECK(folder.path() == run.string());
    CHECK(entries(run) == std::set<std::string>{kReservationFile});
  }
  CHECK(fs::is_empty(run));
}

TEST_CASE("--overwrite refuses a file, a folder that holds no result, and a folder another run writes") {
  Scratch s;
  touch(s.root / "file");
  CHECK(reservationError((s.root / "file").string(), true) ==
        "-o: value '" + (s.root / "file").string() + "': expected a result folder to replace ('" +
            (s.root / "file").string() + "' is a file)");
  fs::create_directories(s.root / "notes");
  touch(s.root / "notes" / "thesis.tex");
  CHECK(reservationError((s.root / "notes").string(), true).find("holds files but no result.json") !=
        std::string::npos);
  CHECK(entries(s.root / "notes") == std::set<std::string>{"thesis.tex"});
  const ReservedFolder live((s.root / "live").string(), false, "", "-o");
  CHECK(reservationError((s.root / "live").string(), true).find("is writing into it") != std::string::npos);
}

TEST_CASE("the reservation of a killed run: a sibling without --overwrite, replaced with it") {
  Scratch s;
  const fs::path run = s.root / "run";
  fs::create_directories(run);
  std::ofstream(run / kReservationFile) << "2147483646\n";  // no such process
  touch(run / "coordinates.mot");                           // half-written by the killed run
  {
    const ReservedFolder folder(run.string(), false, "", "-o");
    CHECK(folder.path() == run.string() + "-2");
  }
  const ReservedFolder folder(run.string(), true, "", "-o");
  CHECK(folder.path() == run.string());
  CHECK(entries(run) == std::set<std::string>{kReservationFile});
}

TEST_CASE("names that cannot be a result folder are UserErrors naming the option and the value") {
  Scratch s;
  CHECK(reservationError("", false) == "-o: value '': expected a folder name");
  CHECK(reservationError("/", false) == "-o: value '/': expected a folder name, not the filesystem root");
  CHECK(reservationError("//", false) == "-o: value '//': expected a folder name, not the filesystem root");
  for (const std::string& name :
       std::vector<std::string>{".", "..", "./", (s.root / ".").string(), (s.root / "..").string()})
    CHECK_MESSAGE(reservationError(name, false).find("is the folder it is in") != std::string::npos, name);
  touch(s.root / "file");
  CHECK(reservationError((s.root / "file" / "run").string(), false) ==
        "-o: value '" + (s.root / "file" / "run").string() +
            "': expected a folder whose parents are folders ('" + (s.root / "file").string() +
            "' is a file)");
  CHECK(reservationError("/proc/crutchgait_run", false).find("expected a folder that can be created") !=
        std::string::npos);
  try {
    ReservedFolder folder("", false, "run.toml", "output.folder");
    FAIL("no error");
  } catch (const UserError& e) {
    CHECK(std::string(e.what()) == "run.toml: output.folder: value '': expected a folder name");
  }
}

TEST_CASE("a folder this user may not write is a UserError before any work") {
  if (::geteuid() == 0) {
    MESSAGE("running as root: permissions do not apply (the /proc case above covers a failed creation)");
    return;
  }
  Scratch s;
  fs::create_directories(s.root / "locked");
  fs::permissions(s.root / "locked", fs::perms::owner_read | fs::perms::owner_exec);
  CHECK(reservationError((s.root / "locked" / "run").string(), false).find("Permission denied") !=
        std::string::npos);
  CHECK(reservationError((s.root / "locked").string(), false).find("Permission denied") != std::string::npos);
  fs::permissions(s.root / "locked", fs::perms::owner_all);
}
