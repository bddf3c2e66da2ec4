// The uncertainty stage's output files: montecarlo.json and montecarlo.csv, and the
// shard files of the Monte Carlo and the sweep (shards.hpp).
#include "common/atomic_write.hpp"
#include "uncertainty/montecarlo.hpp"
#include "uncertainty/sweep.hpp"

namespace sitfly::uncertainty {

void write_montecarlo(const std::filesystem::path& dir, const std::vector<DrawResult>& draws,
                      const MonteCarloOptions& options, const Json& provenance,
                      const std::string& stem) {
  OutputSet out(dir, stem);
  out.stage(dir / (stem + ".json"), dump_json(montecarlo_json(draws, options, provenance)));
  out.stage(dir / (stem + ".csv"),
            montecarlo_csv(draws, options.altitudes_m, options.inputs, options.draws));
  out.commit();
}

std::filesystem::path write_montecarlo_shard(const std::filesystem::path& dir,
                                             const std::vector<DrawResult>& draws,
                                             const MonteCarloOptions& options,
                                             const Json& provenance) {
  std::filesystem::path path = shard_file(dir, "montecarlo", shard_range(options));
  write_file_atomic(path, dump_json(shard_json(draws, options, provenance)));
  return path;
}

std::filesystem::path write_sweep_shard(const std::filesystem::path& dir,
                                        const std::vector<SweepPoint>& points,
                                        const SweepOptions& options, const Json& provenance) {
  std::filesystem::path path = shard_file(dir, "sweep", sweep_shard_range(options));
  write_file_atomic(path, dump_json(sweep_shard_json(points, options, provenance)));
  return path;
}

}  // namespace sitfly::uncertainty
