// SHA-256 digests for provenance (every output names the digests of its inputs).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace sitfly {

/// Lower-case hex SHA-256 of a byte string.
std::string sha256_hex(std::string_view bytes);
/// Lower-case hex SHA-256 of a file's content, streamed. Throws sitfly::Error.
std::string sha256_hex_of_file(const std::filesystem::path& path);

}  // namespace sitfly
