// Shards of a study of many independent runs (the Monte Carlo's draws and Sobol runs,
// the sweep's grid points): which runs a shard flies, the runs shared among threads,
// the shard file, and the merge of the shard files back into the whole study.
//
// Split. Shard i/n (1 <= i <= n) of R runs flies runs [(i-1) R / n, i R / n) (integer
// division): the n ranges are disjoint and cover [0, R) exactly once.
//
// Threads. The runs of a range are taken from an atomic counter by `threads`
// std::threads; each run writes only its own result, stored by run index, so the
// outputs do not depend on scheduling or on the thread count.
//
// Files. A shard file is a JSON object: what every shard of the study must agree on (the
// study's key), "format", the shard {index, count, first, last} and the list of its
// runs. The merge reads any number of shard files in any order; it refuses a file that
// is not JSON (read_json_file's message), has another format or another key, repeats a run, or a
// set that does not hold every run exactly once, each with a one-line sitfly::Error naming the file
// and the rule broken.
#pragma once

#include <algorithm>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "common/json.hpp"

namespace sitfly::uncertainty {

/// Shard i/n of a study of `runs` runs: runs [first, last).
struct ShardRange {
  int index = 1;  ///< i, 1-based
  int count = 1;  ///< n
  long first = 0;
  long last = 0;
};
/// The range of shard index/count (header). Throws sitfly::Error "--shard i/n: need
/// 1 <= i <= n" for any other i, n.
ShardRange shard_range(int index, int count, long runs);

/// Calls job(k) for every k in [first, last), shared among `threads` (at least one: the
/// caller's) by an atomic counter, and progress(done, last - first) after each, from the
/// worker that did it (must be thread-safe; empty: none). `job` must not throw.
void run_shared(long first, long last, int threads, const std::function<void(long)>& job,
                const std::function<void(long, long)>& progress);

/// The {index, count, first, last} object of a shard file.
Json shard_range_json(const ShardRange& range);
/// DIR/<stem>-shard-<i>-of-<n>.json, the name of the shard's file.
std::filesystem::path shard_file(const std::filesystem::path& dir, const std::string& stem,
                                 const ShardRange& range);

/// What a kind of shard file is called in the merge's messages, and where its runs are.
struct ShardFormat {
  std::string format;        ///< "format" of the file, e.g. "sitfly-montecarlo-shard/1"
  std::string what;          ///< e.g. "sweep shard": "not a valid sweep shard file"
  std::string items;         ///< key of the list of runs in the file, e.g. "results"
  std::string item;          ///< a run in the messages, e.g. "draw": "draw 3 is also in ..."
  std::string item_missing;  ///< e.g. "run": "merge: run 3 is missing"
  std::string key_differs;   ///< what differs, e.g. "grid, Monte Carlo settings or model"
};

/// What a merge needs to know of its kind of study.
struct ShardReader {
  ShardFormat format;
  /// The key of a shard file (what every shard must agree on); may throw Json::exception
  /// (the file is then malformed).
  std::function<Json(const Json& file)> key;
  /// Reads one run of a file whose key is `key`, stores it and returns its index; may
  /// throw Json::exception.
  std::function<long(const Json& run, const Json& key)> add;
  /// The number of runs of the study whose key is `key`.
  std::function<long(const Json& key)> runs;
};

/// Read the shard files (header: the merge) through `reader`, which receives every run,
/// file after file; returns the common key.
Json read_shard_files(const std::vector<std::filesystem::path>& files, const ShardReader& reader);

/// The merge of shard files whose runs `read(run, key)` reads into a `Run` (a type with
/// a `long index`): every run once, in index order. `key` receives the common key.
template <class Run>
std::vector<Run> merge_shard_files(const std::vector<std::filesystem::path>& files,
                                   const ShardFormat& format,
                                   const std::function<Json(const Json& file)>& key_of,
                                   const std::function<Run(const Json& run, const Json& key)>& read,
                                   const std::function<long(const Json& key)>& runs, Json* key) {
  std::vector<Run> all;
  const auto add = [&all, &read](const Json& run, const Json& k) {
    all.push_back(read(run, k));
    return all.back().index;
  };
  *key = read_shard_files(files, {format, key_of, add, runs});
  std::sort(all.begin(), all.end(), [](const Run& a, const Run& b) { return a.index < b.index; });
  return all;
}

}  // namespace sitfly::uncertainty
