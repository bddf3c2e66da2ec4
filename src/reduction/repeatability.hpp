// Repeatability from repeated set conditions (spec ../shared/spec/tunnel-campaign-format.md,
// "Reduction, in order", step 9, and the single-line points of a facility's files).
//
// The samples of one point see only the unsteadiness within that point; what changes
// from one setting of a condition to the next (the model's attitude set again, the flow
// state, the zero, slow drifts) they do not see. Where a campaign sets the same
// condition more than once, in one run or across runs, the scatter of those points'
// coefficients is that repeatability, and it is the Type A of each of them:
//
//   - repeat group: points of one configuration whose mean set alpha and beta are within
//     facility.tare_angle_tolerance_deg and whose mean q is within kRepeatQTolerance
//     (relative) of the group's first point (campaign order);
//   - pooled standard deviation per configuration and coefficient over its groups of two
//     or more points (JCGM 100:2008, the GUM, 4.2.4 and 4.2.8; H.3.6 for the pooling):
//         s_p^2 = sum_g sum_i (x_gi - xbar_g)^2 / sum_g (n_g - 1),  nu = sum_g (n_g - 1);
//     s_p is the experimental standard deviation of one point's value (GUM 4.2.2), which
//     is what each reported point is: u_A = s_p with nu_A = nu degrees of freedom
//     (Welch-Satterthwaite and U95 as for every point, statistics.hpp), unless the
//     point's own within-point u_A is larger (a noisier condition, e.g. a stronger wake
//     at high alpha, that pooling over the configuration averages away): it keeps that;
//   - the points of those groups are flagged `repeatability`; a point that is not
//     repeated keeps its within-point Type A (a single-line point has none and stays
//     flagged `single_sample`, with its Type B only).
#pragma once

#include <cstddef>
#include <vector>

#include "campaign/campaign.hpp"
#include "reduction/reduce.hpp"

namespace sitfly::reduction {

/// Two points set the same q when their mean q differ by at most this fraction.
inline constexpr double kRepeatQTolerance = 0.05;

/// The repeat groups of `points` (indices, campaign order), groups of one included.
std::vector<std::vector<std::size_t>> repeat_groups(const std::vector<ReducedPoint>& points,
                                                    double angle_tolerance_deg);

/// Replace the Type A of repeated points by the pooled repeatability (header comment).
void apply_repeatability(std::vector<ReducedPoint>& points, const campaign::Facility& facility);

}  // namespace sitfly::reduction
