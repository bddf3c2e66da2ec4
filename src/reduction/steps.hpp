// The steps of the tunnel-data reduction (spec ../shared/spec/tunnel-campaign-format.md,
// "Reduction, in order"), one header per concept; reduce_campaign() (reduce.hpp) runs
// them in this order:
//
//   step 1      zeros.hpp         zero points, zero drift (zero_at)
//   step 2      calibration.hpp   loads from readings (Calibrator), capacity check
//   steps 3-4   tares.hpp         weight and support tare tables, the analytic weight tare
//               tare_lookup.hpp   which tares a wind run uses, looked up per sample
//   step 5      transfer.hpp      R_BT, tunnel -> body axes, moment transfer to the MRC
//   steps 6-7   coefficients.hpp  wind-axis forces and uncorrected coefficients
//   step 8      corrections.hpp   wall corrections (blockage, lift interference)
//   steps 5-8   sample.hpp        the per-sample composition of steps 5-8 (SampleReduction)
//   step 9      uncertainty.hpp   means, Type A (statistics.hpp), Type B, combined u
//   step 10     air.hpp           density; Reynolds number's viscosity
//
// This header includes them all (for tests and tools that use several steps).
#pragma once

#include "reduction/air.hpp"
#include "reduction/calibration.hpp"
#include "reduction/coefficients.hpp"
#include "reduction/corrections.hpp"
#include "reduction/sample.hpp"
#include "reduction/tare_lookup.hpp"
#include "reduction/tares.hpp"
#include "reduction/transfer.hpp"
#include "reduction/uncertainty.hpp"
#include "reduction/zeros.hpp"
