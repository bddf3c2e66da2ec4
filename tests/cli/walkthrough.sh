#!/usr/bin/env bash
# The README's step-by-step walkthrough ("## Step by step"), run as a new user would: the
# commands between the README's `<!-- walkthrough -->` markers, word for word, in a fresh
# folder (with the repository's tunnel_data/ and tests/data/ beside them), `sitfly` being
# the binary under test. Then checks that the report holds the tunnel points, the
# validation with its Monte Carlo and the jump log's page; that running the walkthrough
# again into the same folders gives the same files, byte for byte; and that a rerun with
# fewer outputs (no Monte Carlo, no --model) leaves no file of the earlier run.
#
# usage: walkthrough.sh SOURCE_DIR SITFLY_EXE
set -euo pipefail
# (grep without -q after a pipe: -q exits at the first match, and under pipefail the
# writer's SIGPIPE would fail the check at random.)
source_dir=$1
exe=$2
work=$(mktemp -d "${TMPDIR:-/tmp}/sitfly-walkthrough-XXXXXX")
trap 'rm -rf "$work"' EXIT
cd "$work"
ln -s "$source_dir/tunnel_data" tunnel_data
mkdir -p tests && ln -s "$source_dir/tests/data" tests/data
sitfly() { "$exe" "$@"; }

fail() {
  echo "walkthrough: $*" >&2
  exit 1
}

# The commands of the README, one per line (comments and blank lines dropped).
steps=$(sed -n '/<!-- walkthrough -->/,/<!-- \/walkthrough -->/p' "$source_dir/README.md" |
  sed -n '/^sitfly /p')
[ "$(printf '%s\n' "$steps" | grep -c .)" -ge 6 ] || fail "README.md: no walkthrough found"
for word in reduce identify validate report log "report .*--log"; do
  printf '%s\n' "$steps" | grep "^sitfly $word" >/dev/null || fail "README.md: the walkthrough lacks '$word'"
done

run_steps() {
  while IFS= read -r line; do
    echo "+ $line" >&2
    eval "$line" >/dev/null || fail "'$line' exited $?"
  done <<<"$steps"
}

listing() { (cd out && find . -type f | sort | xargs sha256sum); }

run_steps
page=out/rep/report.html
[ -f "$page" ] || fail "no $page"
# The tunnel points: circles in the A tunnel group of fig-cx.
sed -n '/data-name="A tunnel"/,/<\/g>/p' out/rep/figures/fig-cx.svg | grep '<circle' >/dev/null ||
  fail "fig-cx holds no tunnel point of configuration A"
grep -q 'No reduced tunnel points' "$page" && fail "the report says it found no tunnel points"
# The validation of A, its flight figures and its Monte Carlo.
grep -q 'verdict: <span class="pass">pass</span>' "$page" || fail "no validation verdict"
[ -f out/rep/figures/fig-A-trajectory.svg ] || fail "no trajectory figure of A"
grep -q '<h3>Monte Carlo (' "$page" || fail "no Monte Carlo section"
# The jump log's page, with its comparison with the tunnel model.
grep -q 'id="log-1"' "$page" || fail "no jump log page"
[ -f out/rep/figures/fig-log-1-vertical-speed.svg ] || fail "no vertical-speed figure of the log"
[ -f out/log/comparison.csv ] || fail "sitfly log --model wrote no comparison.csv"

# The same walkthrough again, into the same folders: the same files, byte for byte.
first=$(listing)
run_steps
[ "$(listing)" = "$first" ] || fail "a rerun into the same folders changed the outputs"

# A rerun with fewer outputs leaves none of the earlier ones.
sitfly validate --model out/ident/A.json -o out/val >/dev/null
[ -e out/val/montecarlo.json ] && fail "validate without --montecarlo left montecarlo.json"
[ -e out/val/montecarlo.csv ] && fail "validate without --montecarlo left montecarlo.csv"
sitfly log tests/data/flysight/fs2/24-09-17/18-56-32/TRACK.CSV --mass 85 -o out/log >/dev/null
[ -e out/log/comparison.csv ] && fail "log without --model left comparison.csv"
sitfly report out/ident --validation out/val --log out/log -o out/rep >/dev/null 2>&1
grep -q '<h3>Monte Carlo (' out/rep/report.html && fail "the report still shows a Monte Carlo"
for f in out/rep/figures/*.svg; do
  grep -q "id=\"$(basename "$f" .svg)\"" out/rep/report.html || fail "$f: not in the page (stale)"
done
echo "walkthrough: $(printf '%s\n' "$steps" | grep -c .) steps, rerun byte-identical, no stale file"
