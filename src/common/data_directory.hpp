// Where the bundled data (data/poses, data/winds) is found: one rule for every kind.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace sitfly {

/// The data directory `kind` ("poses", "winds"): $SITFLY_DATA_DIR/<kind> when the variable
/// is set; else the first `data/<kind>` found walking up from `executable`'s directory
/// (empty: this process's); else the source tree's data/<kind> (compiled in). Does not
/// check that the result exists.
std::filesystem::path data_directory(std::string_view kind,
                                     const std::filesystem::path& executable = {});

/// A name-or-file argument (`--pose sitfly-a`, `--wind westerly-10mps`) names a file when
/// it holds a '/' or ends in `extension` (".toml", ".csv"); else it is a name, the file
/// `directory`/<name><extension>. Returns that file.
std::filesystem::path named_file(std::string_view name_or_file, std::string_view extension,
                                 const std::filesystem::path& directory);
/// Whether `name_or_file` names a file under named_file's rule.
bool names_a_file(std::string_view name_or_file, std::string_view extension);
/// The names (file stems) of the regular files of `directory` ending in `extension`,
/// sorted; none when the directory cannot be read.
std::vector<std::string> names_in(const std::filesystem::path& directory,
                                  std::string_view extension);

}  // namespace sitfly
