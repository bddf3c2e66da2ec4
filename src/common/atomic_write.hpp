// Whole-or-nothing output files.
//
// Every output of sitfly is written through these functions: the content goes to a
// temporary file in the same directory, is flushed to disk (fsync), and is then renamed
// over the destination, so a reader (or a killed process) never sees half a file.
// OutputSet stages several files and publishes them together at commit(); files staged
// but not committed are removed by the destructor, with the directories the staging
// created (a failed command leaves no empty output directory behind). A temporary left by a process
// that was killed (SIGKILL leaves no chance to clean up) is removed the next time the same
// destination is written.
//
// An OutputSet made with a directory and a name owns that set of files in the directory:
// commit() removes the files a previous commit of the same set (same directory, same
// name) published and this one did not, so a rerun into the same folder leaves no file
// of an earlier run beside the new ones. The sets of a directory are listed in
// `<dir>/.sitfly-outputs.json` (kOutputManifest; docs/formats.md), written last, so a
// run killed mid-commit leaves the earlier list and the next commit still removes the
// earlier files. Only files a set listed are ever removed: the user's own files in the
// folder, and other sets (reduce and identify share a folder), are left alone.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace sitfly {

/// Write `content` to `path` atomically (temporary file + fsync + rename). Creates the
/// parent directory. Throws sitfly::Error naming the path on failure.
void write_file_atomic(const std::filesystem::path& path, std::string_view content);

/// The file, in an output directory, that lists the sets of files published there.
inline constexpr const char* kOutputManifest = ".sitfly-outputs.json";

/// A set of output files published together.
class OutputSet {
 public:
  /// A set that owns no directory: commit() publishes its files and removes none.
  OutputSet() = default;
  /// A set that owns the files it publishes in `dir` under `name` (e.g. "identify"):
  /// every staged file must lie under `dir`. Committing a set with nothing staged
  /// removes the files its previous commit published.
  OutputSet(std::filesystem::path dir, std::string name);
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;
  ~OutputSet();

  /// Write `content` to a temporary file beside `path` (not yet visible under `path`).
  void stage(const std::filesystem::path& path, std::string_view content);
  /// Rename every staged file to its destination, in staging order; for an owning set,
  /// then remove the files of its previous commit that were not staged this time and
  /// record this commit's files in the directory's manifest.
  void commit();

 private:
  struct Staged {
    std::filesystem::path temporary;
    std::filesystem::path destination;
  };
  void retire_earlier_files();
  std::filesystem::path dir_;  ///< owned directory (empty: owns none)
  std::string name_;
  std::vector<Staged> staged_;
  std::vector<std::filesystem::path> created_directories_;  ///< in creation order
};

}  // namespace sitfly
