// The output sampler of a flight: the trajectory's samples at the start, every output
// instant k * Options::output_interval_s (inside a step by a partial step from its start,
// Stepper::partial, so as accurate as a step; at a step end the step-end sample) or
// every step, and the end.
#pragma once

#include <cmath>
#include <vector>

#include "simulation/stepper.hpp"

namespace sitfly::simulation {

// Two times closer than this are the same output instant (step ends vs k * interval).
constexpr double kSameTime_s = 1e-9;

/// The trajectory: the start, every output instant k * interval (inside a step by a
/// partial step from its start; at a step end the step-end sample), and the end.
class OutputSampler {
 public:
  OutputSampler(const Options& options, std::vector<Sample>* trajectory);

  void start(const Sample& s) {
    if (out_ != nullptr) {
      out_->push_back(s);
    }
  }

  /// Samples strictly inside (step.t0, t_end).
  void inside(const Dynamics& d, const Stepper& stepper, const Step& step, double t_end);

  /// At a step end: every step, or when it is (within kSameTime_s) an output instant.
  void at_step_end(const Sample& s) {
    if (out_ == nullptr) {
      return;
    }
    if (every_step_) {
      out_->push_back(s);
    } else if (std::abs(time(index_) - s.t_s) <= kSameTime_s) {
      out_->push_back(s);
      out_->back().t_s = time(index_);
      ++index_;
    }
  }

  /// The final sample (an event ends the flight).
  void end(const Sample& s) {
    if (out_ != nullptr) {
      out_->push_back(s);
    }
  }

 private:
  double time(long k) const {
    return whole_per_second_ ? static_cast<double>(k) / per_second_
                             : static_cast<double>(k) * o_.output_interval_s;
  }

  const Options& o_;
  std::vector<Sample>* out_;
  bool every_step_ = false;
  bool whole_per_second_ = false;
  double per_second_ = 0.0;
  long index_ = 1;
};

}  // namespace sitfly::simulation
