// The six aerodynamic coefficients of the tunnel spec ("Axes and signs"), named once for
// every stage:
//
//   Cx = D/(q S), Cy = Side/(q S), Cz = Lift/(q S)       wind-axis forces
//   Cl = L/(q S h), Cm = M/(q S h), Cn = N/(q S h)       body-axis moments about the MRC
//
// in the spec's order (the columns of coefficients.csv). `Coefficient` names one;
// PerCoefficient<T> holds one T per coefficient, indexed by that name (c[Coefficient::Cm],
// never a bare 4), and iterates in the spec's order.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>

namespace sitfly {

enum class Coefficient { Cx, Cy, Cz, Cl, Cm, Cn };
inline constexpr std::size_t kCoefficientCount = 6;
inline constexpr std::array<Coefficient, kCoefficientCount> kAllCoefficients = {
    Coefficient::Cx, Coefficient::Cy, Coefficient::Cz,
    Coefficient::Cl, Coefficient::Cm, Coefficient::Cn};

/// Position in the spec's order: Cx 0, Cy 1, Cz 2, Cl 3, Cm 4, Cn 5.
constexpr std::size_t index(Coefficient c) {
  return static_cast<std::size_t>(c);
}

/// "Cx", "Cy", "Cz", "Cl", "Cm", "Cn".
constexpr std::string_view name(Coefficient c) {
  constexpr std::array<std::string_view, kCoefficientCount> kNames = {"Cx", "Cy", "Cz",
                                                                      "Cl", "Cm", "Cn"};
  return kNames[index(c)];
}

/// The inverse of name(); nullopt for any other text.
constexpr std::optional<Coefficient> coefficient_from_name(std::string_view text) {
  for (const Coefficient c : kAllCoefficients) {
    if (name(c) == text) {
      return c;
    }
  }
  return std::nullopt;
}

/// One T per coefficient, indexed by Coefficient; a plain aggregate (value-initialised
/// by `PerCoefficient<double> v{}`), iterated in the spec's order.
template <class T>
struct PerCoefficient {
  std::array<T, kCoefficientCount> values{};

  /// `value` for every coefficient.
  static constexpr PerCoefficient filled(const T& value) {
    PerCoefficient out;
    out.values.fill(value);
    return out;
  }

  constexpr T& operator[](Coefficient c) { return values[index(c)]; }
  constexpr const T& operator[](Coefficient c) const { return values[index(c)]; }
  constexpr auto begin() { return values.begin(); }
  constexpr auto end() { return values.end(); }
  constexpr auto begin() const { return values.begin(); }
  constexpr auto end() const { return values.end(); }
  bool operator==(const PerCoefficient&) const = default;
};

/// Element-wise sum (for a numeric T).
template <class T>
constexpr PerCoefficient<T> operator+(PerCoefficient<T> a, const PerCoefficient<T>& b) {
  for (std::size_t i = 0; i < kCoefficientCount; ++i) {
    a.values[i] += b.values[i];
  }
  return a;
}

/// Every coefficient times k (for a numeric T).
template <class T>
constexpr PerCoefficient<T> operator*(PerCoefficient<T> a, const T& k) {
  for (T& x : a.values) {
    x *= k;
  }
  return a;
}

}  // namespace sitfly
