// The declared domain of every numeric command-line option: what values it accepts
// (a finite real within bounds, or an integer within bounds), checked in one place
// (parse_options, cli/options.cpp) on the text given, before Boost converts it, with one
// message for every option of every subcommand:
//
//     --parsimony: 'nan' is not a finite number >= 0
//
// NaN and infinities are never accepted. Declare an option with `checked`:
//
//     ("parsimony", checked(&x, non_negative())->default_value(1.0), "...")
//
// parse_options refuses to run a command that has a numeric option declared without
// a domain (plain po::value of a number), so a new option cannot skip the check. The
// domain is printed in --help after the option's argument, e.g. `arg (=1) {a finite
// number >= 0}`.
#pragma once

#include <boost/program_options.hpp>
#include <limits>
#include <string>
#include <string_view>
#include <type_traits>

#include "common/number_format.hpp"

namespace sitfly::cli {

/// What a numeric option accepts. Reals: a finite decimal number (common/number_format's
/// parse_double) in the interval lo..hi, each end open or closed. Integers: a whole
/// decimal number in [ilo, ihi].
struct Domain {
  bool integer = false;
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;
  long long ilo = std::numeric_limits<long long>::min();
  unsigned long long ihi = std::numeric_limits<unsigned long long>::max();
  bool ihi_bounded = false;  ///< ihi was asked for (else it is the type's largest value)

  /// "a finite number > 0", "a number in [0, 1)", "an integer >= 1".
  std::string text() const;
  /// Whether `token` (the option's text as given) is a value of this domain.
  bool accepts(std::string_view token) const;
};

/// Any finite real.
Domain finite();
/// A finite real > 0.
Domain positive();
/// A finite real >= 0.
Domain non_negative();
/// A finite real in [lo, hi] (open ends as asked).
Domain interval(double lo, double hi, bool lo_open = false, bool hi_open = false);
/// An integer >= n (up to the option type's largest value).
Domain integer_at_least(long long n);

/// `d` for an integer option of a type holding [tmin, tmax]: integer bounds within the
/// type's, a real interval turned into the integers inside it.
Domain integer_domain(const Domain& d, long long tmin, unsigned long long tmax);

/// Options whose value semantic carries a Domain.
class HasDomain {
 public:
  virtual ~HasDomain() = default;
  virtual const Domain& domain() const = 0;
};

/// A Boost typed_value that also holds its Domain (and prints it in --help).
template <class T>
class CheckedValue final : public boost::program_options::typed_value<T>, public HasDomain {
 public:
  CheckedValue(T* store, Domain d) : boost::program_options::typed_value<T>(store), domain_(d) {
    if constexpr (std::is_integral_v<T>) {
      domain_ = integer_domain(d, static_cast<long long>(std::numeric_limits<T>::min()),
                               static_cast<unsigned long long>(std::numeric_limits<T>::max()));
    }
  }
  const Domain& domain() const override { return domain_; }
  /// Boost's default_value, its text for --help the shortest that reads back to the same
  /// number (format_double), not lexical_cast's 17 digits ("1e-06", not
  /// "9.9999999999999995e-07").
  using boost::program_options::typed_value<T>::default_value;  // (v, text) as Boost's
  boost::program_options::typed_value<T>* default_value(const T& v) {
    if constexpr (std::is_floating_point_v<T>) {
      return boost::program_options::typed_value<T>::default_value(v, format_double(v));
    } else {
      return boost::program_options::typed_value<T>::default_value(v);
    }
  }
  std::string name() const override {
    return boost::program_options::typed_value<T>::name() + " {" + domain_.text() + "}";
  }

 private:
  Domain domain_;
};

/// po::value(store) with a declared domain. An integer option accepts the integers of
/// `d` (and of its type), a real option the finite reals of `d`.
template <class T>
CheckedValue<T>* checked(T* store, Domain d) {
  static_assert(std::is_arithmetic_v<T> && !std::is_same_v<T, bool>,
                "checked() is for numeric options");
  return new CheckedValue<T>(store, d);  // NOLINT(cppcoreguidelines-owning-memory): Boost owns it
}

/// Whether `semantic` converts to a number (and so needs a domain).
bool is_numeric(const boost::program_options::value_semantic& semantic);

}  // namespace sitfly::cli
