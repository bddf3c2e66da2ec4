#include "common/atomic_write.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <map>
#include <set>
#include <vector>

#include <fmt/format.h>

#include "common/csv_table.hpp"
#include "common/error.hpp"
#include "common/json.hpp"

namespace sitfly {
namespace {

std::filesystem::path temporary_beside(const std::filesystem::path& path) {
  static std::atomic<unsigned> counter{0};
  return path.parent_path() /
         fmt::format(".{}.tmp-{}-{}", path.filename().string(), ::getpid(), counter++);
}

void write_and_sync(const std::filesystem::path& path, std::string_view content) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    throw Error(fmt::format("{}: cannot create file: {}", path.string(), std::strerror(errno)));
  }
  const char* data = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, data, left);
    if (n < 0) {
      if (errno == EINTR) {
        continue;
      }
      const int err = errno;
      ::close(fd);
      ::unlink(path.c_str());
      throw Error(fmt::format("{}: write failed: {}", path.string(), std::strerror(err)));
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    ::unlink(path.c_str());
    throw Error(fmt::format("{}: cannot flush file to disk", path.string()));
  }
}

// Creates the parent directory of `path` and returns the directories this made, the
// deepest first (empty when the parent existed).
std::vector<std::filesystem::path> ensure_parent(const std::filesystem::path& path) {
  std::vector<std::filesystem::path> created;
  const auto parent = path.parent_path();
  if (parent.empty()) {
    return created;
  }
  std::error_code ec;
  for (auto dir = parent; !dir.empty() && !std::filesystem::exists(dir, ec);
       dir = dir.parent_path()) {
    created.push_back(dir);
    if (dir == dir.parent_path()) {
      break;
    }
  }
  std::filesystem::create_directories(parent, ec);
  if (ec) {
    throw Error(fmt::format("{}: cannot create directory: {}", parent.string(), ec.message()));
  }
  return created;
}

// A process killed between writing and renaming leaves ".<name>.tmp-<pid>-<n>" behind.
// Remove those of processes that no longer exist, so a killed run leaves no trace once
// the next run writes the same file.
void remove_stale_temporaries(const std::filesystem::path& path) {
  const std::string prefix = "." + path.filename().string() + ".tmp-";
  std::error_code ec;
  const auto dir = path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path();
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(prefix, 0) != 0) {
      continue;
    }
    const long pid = std::strtol(name.c_str() + prefix.size(), nullptr, 10);
    if (pid > 0 && pid != ::getpid() && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) {
      std::error_code ignored;
      std::filesystem::remove(entry.path(), ignored);
    }
  }
}

void rename_over(const std::filesystem::path& from, const std::filesystem::path& to) {
  std::error_code ec;
  std::filesystem::rename(from, to, ec);
  if (ec) {
    std::filesystem::remove(from, ec);
    throw Error(fmt::format("{}: cannot publish file: {}", to.string(), ec.message()));
  }
}

/// `path` relative to `dir`, or empty when it does not lie under `dir`.
std::filesystem::path relative_under(const std::filesystem::path& path,
                                     const std::filesystem::path& dir) {
  auto base = dir.lexically_normal();
  if (!base.has_filename() && base.has_parent_path()) {
    base = base.parent_path();  // "out/" is "out"
  }
  const auto rel = path.lexically_normal().lexically_relative(base);
  if (rel.empty() || rel.is_absolute() || *rel.begin() == ".." || rel == ".") {
    return {};
  }
  return rel;
}

using Manifest = std::map<std::string, std::set<std::string>>;  ///< set name -> files

Manifest read_manifest(const std::filesystem::path& file) {
  Manifest m;
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) {
    return m;
  }
  const std::string text = read_text_file(file);
  Json j;
  try {
    j = Json::parse(text);
  } catch (const Json::exception&) {
    j = nullptr;
  }
  if (!j.is_object() || !j.contains("sets") || !j["sets"].is_object()) {
    throw Error(fmt::format(
        "{}: not a sitfly-outputs/1 list of the files written here (remove it to write here)",
        file.string()));
  }
  for (const auto& [name, files] : j["sets"].items()) {
    for (const auto& f : files) {
      if (f.is_string()) {
        m[name].insert(f.get<std::string>());
      }
    }
  }
  return m;
}

}  // namespace

void write_file_atomic(const std::filesystem::path& path, std::string_view content) {
  ensure_parent(path);
  remove_stale_temporaries(path);
  const auto tmp = temporary_beside(path);
  write_and_sync(tmp, content);
  rename_over(tmp, path);
}

OutputSet::OutputSet(std::filesystem::path dir, std::string name)
    : dir_(std::move(dir)), name_(std::move(name)) {
  if (dir_.empty()) {
    dir_ = ".";
  }
}

OutputSet::~OutputSet() {
  for (const auto& s : staged_) {
    std::error_code ec;
    std::filesystem::remove(s.temporary, ec);
  }
  // Nothing published: the directories staging made go too (remove() leaves a
  // directory that is not empty, e.g. one another writer has filled meanwhile).
  for (auto dir = created_directories_.rbegin(); dir != created_directories_.rend(); ++dir) {
    std::error_code ec;
    std::filesystem::remove(*dir, ec);
  }
}

void OutputSet::stage(const std::filesystem::path& path, std::string_view content) {
  if (!name_.empty() && relative_under(path, dir_).empty()) {
    throw Error(fmt::format("{}: not inside the output directory {} of the '{}' outputs",
                            path.string(), dir_.string(), name_));
  }
  const auto created = ensure_parent(path);  // deepest first
  created_directories_.insert(created_directories_.end(), created.rbegin(), created.rend());
  remove_stale_temporaries(path);
  const auto tmp = temporary_beside(path);
  write_and_sync(tmp, content);
  staged_.push_back({tmp, path});
}

void OutputSet::commit() {
  for (const auto& s : staged_) {
    rename_over(s.temporary, s.destination);
  }
  if (!name_.empty()) {
    retire_earlier_files();
  }
  staged_.clear();
  created_directories_.clear();
}

void OutputSet::retire_earlier_files() {
  const auto manifest_path = dir_ / kOutputManifest;
  Manifest manifest = read_manifest(manifest_path);
  std::set<std::string> now;
  for (const auto& s : staged_) {
    now.insert(relative_under(s.destination, dir_).generic_string());
  }
  const auto earlier = manifest.find(name_);
  if (earlier == manifest.end() && now.empty()) {
    return;  // nothing written here by this set, before or now
  }
  if (earlier != manifest.end()) {
    for (const auto& f : earlier->second) {
      const std::filesystem::path rel(f);
      if (now.count(f) != 0 || relative_under(dir_ / rel, dir_) != rel.lexically_normal() ||
          f == kOutputManifest) {
        continue;  // written again, or a name that does not stay inside the directory
      }
      std::error_code ec;
      if (std::filesystem::is_regular_file(dir_ / rel, ec)) {
        std::filesystem::remove(dir_ / rel, ec);
      }
    }
  }
  if (now.empty()) {
    manifest.erase(name_);
  } else {
    manifest[name_] = now;
  }
  if (manifest.empty()) {
    std::error_code ec;
    std::filesystem::remove(manifest_path, ec);
    return;
  }
  Json sets = Json::object();
  for (const auto& [name, files] : manifest) {
    sets[name] = Json(std::vector<std::string>(files.begin(), files.end()));
  }
  write_file_atomic(manifest_path, dump_json(Json{{"format", "sitfly-outputs/1"}, {"sets", sets}}));
}

}  // namespace sitfly
