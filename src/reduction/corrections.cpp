// Spec step 8: corrections.hpp.
#include "reduction/corrections.hpp"

#include <cmath>

namespace sitfly::reduction {

WallCorrector::WallCorrector(const WallGeometry& g)
    : closed_(g.section == campaign::TestSection::kClosed),
      eps_sb_(closed_ ? g.corrections.solid_blockage_factor * g.volume_m3 /
                            (g.section_area_m2 * std::sqrt(g.section_area_m2))
                      : 0.0),
      wake_factor_(closed_
                       ? 0.5 * g.corrections.maskell_theta * g.reference_area_m2 / g.section_area_m2
                       : 0.0),
      k_(g.corrections.lift_interference_delta * g.reference_area_m2 / g.section_area_m2) {}

WallCorrected correct_for_walls(const PerCoefficient<double>& Cu, double q_Pa,
                                const WallGeometry& g) {
  return WallCorrector(g).apply(Cu, q_Pa);
}

}  // namespace sitfly::reduction
