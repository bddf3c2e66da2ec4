// Progress of long runs (Monte Carlo, sweeps) on stderr: nothing during the first 2 s,
// then "LABEL: done/total, rate/s, about T s left", redrawn in place on a terminal
// (every 0.25 s) or as a line every 5 s otherwise, and a last line at the end. The
// returned function is thread-safe; `quiet` gives an empty one (no progress at all).
// The environment variable SITFLY_PROGRESS_DELAY_S replaces the 2 s (tests use 0).
// One reporter may serve several runs in turn: a call (0, total), or the first call after
// a run finished, starts the next run's clock, so each run's rate is its own.
#pragma once

#include <functional>
#include <string>

namespace sitfly::cli {

std::function<void(long, long)> progress_reporter(const std::string& label, bool quiet);

}  // namespace sitfly::cli
