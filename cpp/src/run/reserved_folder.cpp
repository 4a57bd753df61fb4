#include "crutchgait/run/reserved_folder.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "crutchgait/user_error.hpp"

namespace crutchgait::run {

namespace fs = std::filesystem;

namespace {

/// Where a folder name came from, for the errors about it.
struct Origin {
  const std::string& file;
  const std::string& key;
  const std::string& value;
};

[[noreturn]] void reject(const Origin& origin, const std::string& expected) {
  throw UserError(origin.file, origin.key, "'" + origin.value + "'", expected);
}

std::string quoted(const fs::path& p) {
  return "'" + p.string() + "'";
}

/// The requested name without trailing slashes; rejects names that cannot be a new result folder.
fs::path checkedName(const Origin& origin) {
  if (origin.value.empty()) reject(origin, "a folder name");
  std::string name = origin.value;
  while (name.size() > 1 && name.back() == '/') name.pop_back();
  if (name == "/") reject(origin, "a folder name, not the filesystem root");
  const std::string last = fs::path(name).filename().string();
  if (last == "." || last == "..")
    reject(origin, "the name of a folder for the result ('" + last + "' is the folder it is in)");
  return name;
}

/// An ancestor of `folder` that is a file is an error (nothing can be created under it).
void rejectFileAncestor(const fs::path& folder, const Origin& origin) {
  for (fs::path p = folder.parent_path(); !p.empty(); p = p.parent_path()) {
    std::error_code ec;
    const fs::file_status status = fs::status(p, ec);
    if (fs::exists(status)) {
      if (!fs::is_directory(status))
        reject(origin, "a folder whose parents are folders (" + quoted(p) + " is a file)");
      break;
    }
    if (p == p.parent_path()) break;
  }
}

/// Creates the folders above `folder`; an ancestor that is a file, or one that cannot be created, is an
/// error.
void createParent(const fs::path& folder, const Origin& origin) {
  const fs::path parent = folder.parent_path();
  if (parent.empty()) return;
  rejectFileAncestor(folder, origin);
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec) reject(origin, "a folder that can be created (" + quoted(parent) + ": " + ec.message() + ")");
}

/// Creates `path` only if it does not exist; the descriptor, or -1 with errno set.
int createExclusively(const fs::path& path) {
  return ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
}

/// The process named in a reservation file; 0 when it names none (being written, or unreadable).
long reservingProcess(const fs::path& reservation) {
  std::ifstream in(reservation);
  long pid = 0;
  in >> pid;
  return in ? pid : 0;
}

/// A reservation file left by a run that ended without giving it up (killed).
bool isStale(const fs::path& reservation) {
  const long pid = reservingProcess(reservation);
  return pid > 0 && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
}

bool holdsOnly(const fs::path& folder, const fs::path& entry) {
  for (const fs::directory_entry& e : fs::directory_iterator(folder))
    if (e.path().filename() != entry.filename()) return false;
  return true;
}

void removeAllBut(const fs::path& folder, const fs::path& keep) {
  for (const fs::directory_entry& e : fs::directory_iterator(folder))
    if (e.path().filename() != keep.filename()) fs::remove_all(e.path());
}

/// Creates `reservation` holding this process's id; false when another run holds it. With `take_over`, a
/// reservation left by a killed run is replaced (`replaced` set) and one of a live run is an error.
bool createReservation(const fs::path& reservation, bool take_over, const Origin& origin, bool& replaced) {
  int fd = createExclusively(reservation);
  std::error_code ec;
  if (fd < 0 && errno == EEXIST && take_over) {
    if (!isStale(reservation))
      reject(origin, "a folder no other run is writing (process " +
                         std::to_string(reservingProcess(reservation)) + " is writing into it)");
    fs::remove(reservation, ec);
    replaced = true;
    fd = createExclusively(reservation);
  }
  if (fd < 0) {
    if (errno == EEXIST) return false;
    reject(origin, "a folder this run may write (" + quoted(reservation.parent_path()) + ": " +
                       std::strerror(errno) + ")");
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  const bool written = ::write(fd, pid.data(), pid.size()) == static_cast<ssize_t>(pid.size());
  const int write_error = errno;
  ::close(fd);
  if (written) return true;
  fs::remove(reservation, ec);
  reject(origin, "a folder this run may write (" + quoted(reservation.parent_path()) + ": " +
                     std::strerror(write_error) + ")");
}

[[noreturn]] void rejectForeignFolder(const fs::path& folder, const Origin& origin) {
  reject(origin, "a result folder to replace (" + quoted(folder) + " holds files but no result.json)");
}

[[noreturn]] void rejectFile(const fs::path& folder, const Origin& origin) {
  reject(origin, "a result folder to replace (" + quoted(folder) + " is a file)");
}

/// The outcome of trying to claim one folder.
struct Claim {
  bool claimed = false;
  bool created = false;  ///< the folder did not exist before
  std::string why_not;   ///< when not claimed: "is not empty", ...
};

/// Claims `folder` by creating its reservation file exclusively; with `overwrite`, also a folder that holds
/// an earlier result, which it empties.
Claim claim(const fs::path& folder, bool overwrite, const Origin& origin) {
  Claim out;
  out.created = ::mkdir(folder.c_str(), 0777) == 0;
  if (!out.created && errno != EEXIST)
    reject(origin, "a folder that can be created (" + quoted(folder) + ": " + std::strerror(errno) + ")");
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) {
    if (overwrite) rejectFile(folder, origin);
    out.why_not = "is a file";
    return out;
  }
  const fs::path reservation = folder / kReservationFile;
  bool earlier_run_killed = false;
  if (!createReservation(reservation, overwrite, origin, earlier_run_killed)) {
    out.why_not = "is being written by another run";
    return out;
  }
  out.claimed = true;
  if (holdsOnly(folder, reservation)) return out;
  if (!overwrite) {
    fs::remove(reservation, ec);
    out.claimed = false;
    out.why_not = "is not empty";
    return out;
  }
  if (!earlier_run_killed && !fs::exists(folder / "result.json")) {
    fs::remove(reservation, ec);
    rejectForeignFolder(folder, origin);
  }
  removeAllBut(folder, reservation);
  return out;
}

}  // namespace

ReservedFolder::ReservedFolder(const std::string& requested, bool overwrite, const std::string& file,
                               const std::string& key) {
  const Origin origin{file, key, requested};
  const fs::path base = checkedName(origin);
  createParent(base, origin);
  std::string why_not_requested;
  for (int k = 1;; ++k) {
    const fs::path candidate = k == 1 ? base : fs::path(base.string() + "-" + std::to_string(k));
    const Claim c = claim(candidate, overwrite && k == 1, origin);
    if (c.claimed) {
      path_ = candidate.string();
      created_ = c.created;
      if (k > 1) note_ = quoted(base) + " " + why_not_requested + "; the result goes to " + quoted(candidate);
      return;
    }
    if (k == 1) why_not_requested = c.why_not;
  }
}

void checkResultDestination(const std::string& requested, bool overwrite, const std::string& file,
                            const std::string& key) {
  const Origin origin{file, key, requested};
  const fs::path folder = checkedName(origin);
  rejectFileAncestor(folder, origin);
  std::error_code ec;
  if (!overwrite || !fs::exists(folder, ec)) return;
  if (!fs::is_directory(folder, ec)) rejectFile(folder, origin);
  if (!fs::is_empty(folder, ec) && !fs::exists(folder / "result.json", ec) &&
      !fs::exists(folder / kReservationFile, ec))
    rejectForeignFolder(folder, origin);
}

ReservedFolder::~ReservedFolder() {
  std::error_code ec;
  fs::remove(fs::path(path_) / kReservationFile, ec);
  if (created_ && fs::is_empty(path_, ec)) fs::remove(path_, ec);
}

}  // namespace crutchgait::run
