// Trim of an identified configuration: the approach angle where the pitching moment
// about the moment reference centre vanishes and restores,
//
//   Cm(alpha*) = 0,   dCm/dalpha(alpha*) < 0       (static stability, Etkin & Reid,
//                                                  Dynamics of Flight, sec. 2.3)
//
// searched over Cm's identified range: a scan every `scan_step_deg` finds sign changes
// from + to -, bisection refines them. Its standard uncertainty follows from the
// implicit-function theorem, u(alpha*) = u_Cm(alpha*) / |dCm/dalpha|, with u_Cm the
// 1-sigma band of the fitted mean. With several stable trims the steepest (most stable)
// is reported and all are listed in the statement; with none, the statement says so.
#pragma once

#include "aero/model.hpp"

namespace sitfly::identification {

aero::Trim find_trim(const aero::Model& model, double scan_step_deg = 0.05);

}  // namespace sitfly::identification
