#include "uncertainty/shards.hpp"

#include <algorithm>
#include <atomic>
#include <set>
#include <thread>

#include <fmt/format.h>

#include "common/error.hpp"

namespace sitfly::uncertainty {

ShardRange shard_range(int index, int count, long runs) {
  if (count < 1 || index < 1 || index > count) {
    throw Error(fmt::format("--shard {}/{}: need 1 <= i <= n", index, count));
  }
  return {index, count, (index - 1) * runs / count, index * runs / count};
}

void run_shared(long first, long last, int threads, const std::function<void(long)>& job,
                const std::function<void(long, long)>& progress) {
  std::atomic<long> next{first};
  std::atomic<long> done{0};
  const auto worker = [&] {
    for (long k = next++; k < last; k = next++) {
      job(k);
      if (progress) {
        progress(++done, last - first);
      }
    }
  };
  std::vector<std::thread> pool;
  for (int i = 1; i < std::max(1, threads); ++i) {
    pool.emplace_back(worker);
  }
  worker();
  for (auto& t : pool) {
    t.join();
  }
}

Json shard_range_json(const ShardRange& r) {
  return {{"index", r.index}, {"count", r.count}, {"first", r.first}, {"last", r.last}};
}

std::filesystem::path shard_file(const std::filesystem::path& dir, const std::string& stem,
                                 const ShardRange& r) {
  return dir / fmt::format("{}-shard-{}-of-{}.json", stem, r.index, r.count);
}

Json read_shard_files(const std::vector<std::filesystem::path>& files, const ShardReader& reader) {
  const ShardFormat& f = reader.format;
  if (files.empty()) {
    throw Error("merge: no shard files given");
  }
  std::set<long> seen;
  Json reference;
  for (const auto& file : files) {
    const Json j = read_json_file(file);
    if (j.value("format", std::string()) != f.format) {
      throw Error(fmt::format("{}: key 'format' must be \"{}\"", file.string(), f.format));
    }
    try {
      const Json key = reader.key(j);
      if (reference.is_null()) {
        reference = key;
      } else if (key != reference) {
        throw Error(fmt::format("{}: {} differ from {}", file.string(), f.key_differs,
                                files.front().string()));
      }
      for (const auto& run : j.at(f.items)) {
        const long index = reader.add(run, reference);
        if (!seen.insert(index).second) {
          throw Error(
              fmt::format("{}: {} {} is also in another shard", file.string(), f.item, index));
        }
      }
    } catch (const Json::exception& e) {
      throw Error(fmt::format("{}: malformed {} ({})", file.string(), f.what, e.what()));
    }
  }
  const long n = reader.runs(reference);
  if (static_cast<long>(seen.size()) != n) {
    throw Error(fmt::format("merge: the shards hold {} of the {} {}s (missing shard?)", seen.size(),
                            n, f.item));
  }
  long k = 0;
  for (const long index : seen) {
    if (index != k) {
      throw Error(fmt::format("merge: {} {} is missing", f.item_missing, k));
    }
    ++k;
  }
  return reference;
}

}  // namespace sitfly::uncertainty
