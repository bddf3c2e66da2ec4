// Spec steps 5-8 per sample: sample.hpp.
#include "reduction/sample.hpp"

#include "common/units.hpp"

namespace sitfly::reduction {

SampleReduction::SampleReduction(const campaign::Campaign& c)
    : tunnel_axes_(c.balance.axes == campaign::BalanceAxes::kTunnel),
      d_m_(c.model.mrc_from_bmc_m),
      S_m2_(c.model.reference_area_m2),
      h_m_(c.model.reference_length_m),
      upflow_rad_(deg_to_rad(c.facility.upflow_deg)),
      walls_(WallGeometry{c.facility.test_section, c.facility.section_area_m2(), c.model.volume_m3,
                          c.model.reference_area_m2, c.facility.corrections}) {}

}  // namespace sitfly::reduction
