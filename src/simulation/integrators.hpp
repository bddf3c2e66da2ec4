// The integrators of the equations of motion (dynamics.hpp): their names, the Butcher
// tables and one step of each.
//
//  - kRk4: classical fixed-step Runge-Kutta 4 (Hairer, Norsett & Wanner, "Solving ODEs I",
//    sec. II.1).
//  - kDormandPrince: Dormand-Prince 5(4) with its embedded error estimate and FSAL
//    (Dormand & Prince 1980; Hairer I, sec. II.4 and II.5).
//
// The step control (Dormand-Prince's adaptive step, the rules a step must satisfy) is the
// Stepper's (stepper.hpp).
#pragma once

#include <optional>
#include <string_view>

#include "simulation/dynamics.hpp"

namespace sitfly::simulation {

enum class Integrator { kRk4, kDormandPrince };
std::string_view name(Integrator integrator);  ///< "rk4", "dormand-prince"
/// "rk4", "dormand-prince" or its short name "dopri5"; nullopt for any other text.
std::optional<Integrator> integrator_from_name(std::string_view name);

/// One RK4 step of length h from (t, x) with k1 = f(t, x) given.
StateVector rk4_step(const Dynamics& d, double t, const StateVector& x, double h,
                     const StateVector& k1);

/// One Dormand-Prince step from (t, x) with k1 = f(t, x). Returns the 5th-order solution,
/// its error estimate and k7 = f(t + h, x_new) (FSAL), with the sample at x_new if asked
/// (each output only when its pointer is not null).
StateVector dormand_prince_step(const Dynamics& d, double t, const StateVector& x, double h,
                                const StateVector& k1, StateVector* error, StateVector* k7_out,
                                Sample* end_sample);

/// One integrator step of length h from (t, x), without renormalisation: RK4, or the
/// 5th-order Dormand-Prince solution. `error` (if not null) receives the embedded
/// error estimate (Dormand-Prince; zero for RK4).
StateVector integrator_step(const Dynamics& dynamics, Integrator integrator, double t_s,
                            const StateVector& x, double h_s, StateVector* error = nullptr);

}  // namespace sitfly::simulation
