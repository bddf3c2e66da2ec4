#include "simulation/output_sampling.hpp"

#include <cmath>

namespace sitfly::simulation {

OutputSampler::OutputSampler(const Options& options, std::vector<Sample>* trajectory)
    : o_(options), out_(options.record_trajectory ? trajectory : nullptr) {
  every_step_ = o_.output_interval_s <= 0.0;
  // Output instants k * interval; when the interval is 1/n s they are computed as k / n,
  // which is the correctly rounded decimal (0.3, not 0.30000000000000004).
  const double per_second = every_step_ ? 0.0 : 1.0 / o_.output_interval_s;
  whole_per_second_ =
      !every_step_ && std::abs(per_second - std::round(per_second)) < 1e-9 && per_second >= 1.0;
  per_second_ = std::round(per_second);
}

void OutputSampler::inside(const Dynamics& d, const Stepper& stepper, const Step& step,
                           double t_end) {
  if (out_ == nullptr || every_step_) {
    return;
  }
  while (time(index_) < t_end - kSameTime_s) {
    const double to = time(index_);
    out_->push_back(d.sample(to, stepper.partial(to - step.t0)));
    ++index_;
  }
}

}  // namespace sitfly::simulation
