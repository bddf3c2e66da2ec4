#!/usr/bin/env bash
# A sharded Monte Carlo and a sharded sweep run through GNU parallel by scripts/shard and
# merged must equal the unsharded runs byte for byte (run by CTest: ShardThroughGnuParallel).
#   tests/uncertainty/shard_test.sh SITFLY SOURCE_DIR
set -euo pipefail
sitfly="$1"
source_dir="$2"
model="$source_dir/identification/sitfly-2010/A.json"
poses="$source_dir/data/poses"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/sitfly-shard-test.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
# Short drops: the property (sharding changes nothing), not the figures.
mc=(validate --model "$model" --pose-dir "$poses" --altitude 600 --montecarlo 7 --sobol 3
    --threads 1 --quiet --no-check-table)
"$sitfly" "${mc[@]}" -o "$tmp/mc-whole" >/dev/null
"$source_dir/scripts/shard" --jobs 2 3 "$tmp/mc-sharded" -- "$sitfly" "${mc[@]}" >/dev/null
for f in montecarlo.json montecarlo.csv; do
  cmp "$tmp/mc-whole/$f" "$tmp/mc-sharded/$f"
done
if ls "$tmp/mc-sharded"/montecarlo-shard-* >/dev/null 2>&1; then
  echo "shard files left behind" >&2
  exit 1
fi

sw=(sweep --model "$model" --pose-dir "$poses" --altitude 600 --mass 60:80:10
    --height 1.6:1.8:0.2 --montecarlo 3 --threads 1 --quiet)
"$sitfly" "${sw[@]}" -o "$tmp/sw-whole" >/dev/null
"$source_dir/scripts/shard" --jobs 2 4 "$tmp/sw-sharded" -- "$sitfly" "${sw[@]}" >/dev/null
for f in sweep.csv sweep.json sweep.svg; do
  cmp "$tmp/sw-whole/$f" "$tmp/sw-sharded/$f"
done
# The Slurm path writes a job array and a merge held until it succeeds.
"$source_dir/scripts/shard" --engine slurm --dry-run 5 "$tmp/slurm" -- "$sitfly" "${sw[@]}" \
  >/dev/null
grep -q -- '--array=1-5' "$tmp/slurm/shards.sbatch"
grep -q -- '--shard "${SLURM_ARRAY_TASK_ID}/5"' "$tmp/slurm/shards.sbatch"
grep -q -- '--merge' "$tmp/slurm/merge.sbatch"
echo "sharded Monte Carlo and sweep equal the unsharded runs"
