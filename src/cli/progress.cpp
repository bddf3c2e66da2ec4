#include "cli/progress.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <mutex>

#include <fmt/format.h>

namespace sitfly::cli {

std::function<void(long, long)> progress_reporter(const std::string& label, bool quiet) {
  if (quiet) {
    return {};
  }
  using Clock = std::chrono::steady_clock;
  struct State {
    std::mutex mutex;
    Clock::time_point start = Clock::now();
    Clock::time_point last_print{};
    bool printed = false;
    bool finished = false;  ///< the last call finished a run
    bool tty = isatty(STDERR_FILENO) != 0;
  };
  auto state = std::make_shared<State>();
  // SITFLY_PROGRESS_DELAY_S: the quiet first seconds (2 by default; tests set 0).
  double delay_s = 2.0;
  if (const char* env = std::getenv("SITFLY_PROGRESS_DELAY_S")) {
    delay_s = std::strtod(env, nullptr);
  }
  return [state, label, delay_s](long done, long total) {
    const std::lock_guard<std::mutex> lock(state->mutex);
    const auto now = Clock::now();
    // A run begins: (0, total) says so, and so does the first call after a finished run
    // (one reporter serves every configuration of a pipeline): its rate and time are
    // its own, counted from here.
    if (done == 0 || state->finished) {
      state->start = now;
      state->printed = false;
      state->finished = false;
      if (done == 0) {
        return;
      }
    }
    const double elapsed = std::chrono::duration<double>(now - state->start).count();
    const bool finished = done >= total;
    state->finished = finished;
    if (elapsed < delay_s && !(finished && state->printed)) {
      return;
    }
    const double since = std::chrono::duration<double>(now - state->last_print).count();
    if (!finished && state->printed && since < (state->tty ? 0.25 : 5.0)) {
      return;
    }
    const double rate = elapsed > 0.0 ? static_cast<double>(done) / elapsed : 0.0;
    const double left = rate > 0.0 ? static_cast<double>(total - done) / rate : 0.0;
    const std::string line = finished ? fmt::format("{}: {}/{} done in {:.1f} s ({:.0f}/s)", label,
                                                    done, total, elapsed, rate)
                                      : fmt::format("{}: {}/{} ({:.0f}/s, about {:.0f} s left)",
                                                    label, done, total, rate, left);
    if (state->tty) {
      std::cerr << "\r" << line << "\x1b[K" << (finished ? "\n" : "") << std::flush;
    } else {
      std::cerr << line << "\n" << std::flush;
    }
    state->printed = true;
    state->last_print = now;
  };
}

}  // namespace sitfly::cli
