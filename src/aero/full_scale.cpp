#include "aero/full_scale.hpp"

namespace sitfly::aero {

FullScale full_scale(const Reference& reference, double stature_m) {
  FullScale f;
  f.L_over_h = stature_m / reference.length_m;  // docs/NOTATION.md: lengths scale by L/h
  f.area_m2 = reference.area_m2 * f.L_over_h * f.L_over_h;
  f.length_m = stature_m;
  f.p_RoMrc_B_m = reference.p_RoMrc_B_m * f.L_over_h;
  return f;
}

}  // namespace sitfly::aero
