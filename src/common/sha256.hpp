// SHA-256 digests for provenance (every output names the digests of its inputs).
#pragma once

#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

namespace sitfly {

/// Incremental SHA-256 (FIPS 180-4, by OpenSSL's EVP interface): feed the bytes in pieces,
/// then take the digest once. Lets a streaming reader hash the bytes it parses, so a
/// provenance digest names exactly what was read, without a second pass over the file.
class Sha256 {
 public:
  Sha256();
  ~Sha256();
  Sha256(Sha256&&) noexcept;
  Sha256& operator=(Sha256&&) noexcept;
  Sha256(const Sha256&) = delete;
  Sha256& operator=(const Sha256&) = delete;

  void update(const void* data, std::size_t n);
  /// Lower-case hex digest of everything fed so far; ends the hash (call once).
  std::string hex_digest();

 private:
  struct Context;
  std::unique_ptr<Context> ctx_;
};

/// Lower-case hex SHA-256 of a byte string.
std::string sha256_hex(std::string_view bytes);
/// Lower-case hex SHA-256 of a file's content, streamed. Throws sitfly::Error.
std::string sha256_hex_of_file(const std::filesystem::path& path);

}  // namespace sitfly
