// The result folder of a run, claimed before the solve so that no other run can write into it: a run never
// replaces or mixes with another run's files unless asked to, and an unusable destination is reported
// before any work.
#pragma once

#include <string>

namespace crutchgait::run {

/// The file a run keeps in its result folder from the claim until its files are written (it holds the
/// run's process id). Another run finding it takes the next numbered sibling.
inline constexpr const char* kReservationFile = ".crutchgait-run";

/// A result folder claimed for one run. The claim is atomic (the reservation file is created exclusively),
/// so of two runs asking for the same folder at the same moment one gets it and the other the next
/// numbered sibling.
class ReservedFolder {
 public:
  /// Claims `requested` (trailing slashes ignored) when it does not exist or is an empty directory;
  /// otherwise (it holds files, or another run claimed it) the first of `<requested>-2`, `<requested>-3`,
  /// ... that can be claimed. With `overwrite`, `requested` itself, emptied of every file of the earlier
  /// run. `file` and `key` say where the name came from (a configuration file and "output.folder", or ""
  /// and a command-line option) for the UserError thrown when the name is empty, the filesystem root, '.'
  /// or '..'; its parent cannot be created or lies under a file; the folder cannot be created or written;
  /// or, with `overwrite`, it is a file, holds files that are no result folder's (no result.json), or is
  /// claimed by a run that is still going.
  ReservedFolder(const std::string& requested, bool overwrite, const std::string& file,
                 const std::string& key);
  /// Gives up the claim: removes the reservation file, and the folder when the claim created it and it
  /// is still empty (a run that failed before writing leaves nothing behind).
  ~ReservedFolder();
  ReservedFolder(const ReservedFolder&) = delete;
  ReservedFolder& operator=(const ReservedFolder&) = delete;

  /// The claimed folder.
  const std::string& path() const { return path_; }
  /// Why the claimed folder is not the one requested ("'<requested>' is not empty; the result goes to ..."),
  /// "" when it is.
  const std::string& note() const { return note_; }

 private:
  std::string path_, note_;
  bool created_ = false;
};

/// What ReservedFolder would refuse about `requested` without claiming or creating anything (for a check
/// before a run): a name that cannot be a result folder, a parent that is a file and, with `overwrite`, a
/// file or a folder of files that are no result's.
void checkResultDestination(const std::string& requested, bool overwrite, const std::string& file,
                            const std::string& key);

}  // namespace crutchgait::run
