// Output directory of a run (--out DIR): atomic writes through a temporary name and a rename.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <filesystem>
#include <memory>
#include <set>
#include <string>

namespace aspi::io {

/// The output directory of a run. Nothing is created until the first write, so a run that
/// fails on its input leaves no directory behind. Each file is written to `DIR/.name.tmp` and
/// renamed to `DIR/name` (atomic on POSIX), so an interrupted run never leaves a half file.
///
/// A failed write (directory not creatable, disk full, ...) throws std::runtime_error naming
/// the path; the temporary file is removed. Mapping that to an exit code is the app's job
/// (kExitInput for an unwritable --out).
class RunDirectory {
 public:
  explicit RunDirectory(std::filesystem::path directory);

  /// Writes `content` to DIR/name. `name` is relative and may contain sub-folders
  /// ("vtu/step_0001.vtu"), which are created; an absolute name or one with ".." is
  /// std::invalid_argument.
  void write(const std::string& name, const std::string& content) const;

  /// Writes `value` as pretty JSON (2-space indent, trailing newline). A NaN or infinite
  /// number anywhere in it is core::ComputationError (see json_number.hpp) and nothing is
  /// written.
  void write_json(const std::string& name, const nlohmann::json& value) const;

  std::filesystem::path path() const { return directory_; }

  /// Records `name` as written by this run although another writer put it there (a streamed
  /// part file renamed into place, the solver's checkpoint), for the manifest.
  void record(const std::string& name) const;
  /// Every name written or recorded so far, through this object or its copies (which share the
  /// record), relative to the directory: what io::update_manifest lists.
  std::set<std::string> written() const;

  /// From now on (for this object and its copies) every new name is listed in the directory's
  /// manifest before its file is made: the manifest then holds the earlier run's files and this
  /// run's so far, so a run killed outright (SIGKILL, power loss) leaves no file that the next
  /// run's io::update_manifest does not know about. Runs that keep a manifest turn it on first.
  void journal() const { *journal_ = true; }
  /// Lists `name` in the manifest (when journalling) for a file another writer is about to make
  /// (the solver's checkpoint, a streamed part file), without recording it as written.
  void expect(const std::string& name) const;

 private:
  void list(const std::filesystem::path& relative) const;  // journal one new name
  std::filesystem::path directory_;
  std::shared_ptr<std::set<std::string>> written_;
  std::shared_ptr<std::set<std::string>> listed_;  // names this run journalled already
  std::shared_ptr<bool> journal_;
};

}  // namespace aspi::io
