// The bases of the coefficient models: the one definition of every structure.
//
// Included by aero/model.hpp; do not include directly. evaluate_structure<T>() is
// generic in T so the identifier differentiates it with Ceres (T = ceres::Jet) and the
// simulator evaluates it with T = double: the fitted and the flown curves are the same
// code. alpha is in radians; every parameter is dimensionless (polynomial coefficient p_k
// is per rad^k). The parameter vector p is laid out as follows (names as written by
// structure_parameter_names()):
//
//   fourier-K      [a0, a1, b1, a2, b2, ..., aK, bK]            (1 + 2K parameters)
//                  C = a0 + sum_{k=1..K} (a_k cos k alpha + b_k sin k alpha)
//   polynomial-K   [p0, p1, ..., pK]                              (K + 1 parameters)
//                  C = sum_{k=0..K} p_k alpha^k                   (Horner's scheme)
//   crossflow      Cx, Cz: [CA0, CA1, CN1, CN2]                   (4 parameters)
//                  body-axis axial and normal force (Hoerner, Fluid-Dynamic Drag,
//                  ch. 3; Allen & Perkins' cross-flow model NACA TR-1048):
//                    CA = CA0 + CA1 cos a |cos a|
//                    CN = CN1 sin 2a + CN2 sin a |sin a|
//                  rotated to the spec's wind axes. With X = -CA q S, Z = -CN q S at
//                  beta = 0, the spec's D = -(X cos a + Z sin a) and
//                  Lift = X sin a - Z cos a give
//                    Cx = CA cos a + CN sin a,     Cz = CN cos a - CA sin a.
//                  Cy, Cl, Cm, Cn: [m0, m1, m2]                   (3 parameters)
//                    C = m0 + m1 sin 2a + m2 sin a |sin a|   (cross-flow-like moment)
//   zero           []                                             (0 parameters)
//                    C = 0 (the null structure, bottom of every hierarchy)
//   crossflow-joint  Cx, Cz only: [CA0, CA1, CN1, CN2], the crossflow basis above with
//                  ONE parameter vector fitted to Cx and Cz together (stacked residuals);
//                  CN1 is then identifiable (the per-coefficient degeneracy
//                  cos a = cos^3 a + sin^2 a cos a is broken by the second coefficient).
//   polar          Cx only: [Cx0, k, Cz0]                         (3 parameters)
//                    Cx = Cx0 + k (Cz(alpha) - Cz0)^2             (parabolic drag polar,
//                  Anderson, Aircraft Performance and Design, eq. 2.47), with Cz(alpha)
//                  the lift coefficient of the same model, passed in as `cz`.
#pragma once

#include <cmath>
#include <cstddef>
#include <stdexcept>

namespace sitfly::aero {

template <typename T>
T evaluate_structure(const Structure& structure, Coefficient c, const T* p, const T& alpha_rad,
                     const T& cz) {
  using std::abs;
  using std::cos;
  using std::sin;
  switch (structure.kind) {
    case StructureKind::kFourier: {
      T sum = p[0];
      // ptrdiff_t: the coefficient index 2k is a pointer offset (no int product widened).
      for (std::ptrdiff_t k = 1; k <= structure.order; ++k) {
        const T ka = T(static_cast<double>(k)) * alpha_rad;
        sum += p[2 * k - 1] * cos(ka) + p[2 * k] * sin(ka);
      }
      return sum;
    }
    case StructureKind::kPolynomial: {
      T sum = p[structure.order];
      for (int k = structure.order - 1; k >= 0; --k) {
        sum = sum * alpha_rad + p[k];
      }
      return sum;
    }
    case StructureKind::kZero:
      return T(0.0);
    case StructureKind::kCrossFlowJoint:
    case StructureKind::kCrossFlow: {
      const T s = sin(alpha_rad);
      const T co = cos(alpha_rad);
      if (c == Coefficient::Cx || c == Coefficient::Cz) {
        const T ca = p[0] + p[1] * co * abs(co);
        const T cn = p[2] * T(2.0) * s * co + p[3] * s * abs(s);
        return c == Coefficient::Cx ? T(ca * co + cn * s) : T(cn * co - ca * s);
      }
      if (structure.kind == StructureKind::kCrossFlowJoint) {
        throw std::invalid_argument("the joint cross-flow structure is defined for Cx and Cz only");
      }
      return p[0] + p[1] * T(2.0) * s * co + p[2] * s * abs(s);
    }
    case StructureKind::kPolar: {
      if (c != Coefficient::Cx) {
        throw std::invalid_argument("the polar structure is defined for Cx only");
      }
      const T d = cz - p[2];
      return p[0] + p[1] * d * d;
    }
  }
  throw std::invalid_argument("unknown structure kind");
}

}  // namespace sitfly::aero
