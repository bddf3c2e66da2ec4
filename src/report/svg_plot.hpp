// A small, deterministic SVG plotting module for the HTML report.
//
// A Plot is a 2-D chart: a rectangular data area with ticked and labelled axes, and
// series drawn in the order they were added: lines (polylines), points with optional
// vertical error bars, shaded bands (a lower and an upper curve), histograms (bars over
// bin edges), vertical marker lines and named vertical spans. A legend lists every named
// series but the spans, which carry their names inside them.
//
// Axis ranges: when not fixed in the Options they cover every value of every series,
// widened to the "nice" ticks of nice_ticks() (1, 2, 2.5 or 5 times a power of ten).
// With `equal_aspect` one data unit has the same length on both axes (trajectories).
//
// The output text depends only on the inputs: pixel coordinates are printed with two
// decimals and every data value the figure claims is carried exactly (shortest
// round-trip text, format_double) in `data-x`, `data-y`, `data-count` attributes of
// the marks, so tests and readers can check a figure against its source file.
//
// Usage:
//   Plot p({.title = "Cx vs alpha", .x_label = "alpha (deg)", .y_label = "Cx (-)"});
//   p.band("1-sigma band", alpha, lo, hi, Color(0));
//   p.line("fit", alpha, cx, Color(0));
//   p.points("tunnel", alpha_pts, cx_pts, u_cx_pts, Color(0));
//   std::string svg = p.svg();
#pragma once

#include "common/text.hpp"  // xml_escape

#include <optional>
#include <string>
#include <vector>

namespace sitfly::report {

/// One of eight distinguishable colours (Okabe-Ito palette), cycling.
std::string color(int index);

/// Tick positions covering [lo, hi] with about `target` intervals, on a 1-2-2.5-5
/// sequence; the first tick is <= lo and the last >= hi. lo == hi is widened by 1.
std::vector<double> nice_ticks(double lo, double hi, int target = 6);

/// Text of a tick value: at most 6 significant digits, no trailing zeros.
std::string tick_label(double value);

class Plot {
 public:
  struct Options {
    std::string title{};
    std::string x_label{};  ///< with its unit, e.g. "approach angle alpha (deg)"
    std::string y_label{};  ///< with its unit
    double width_px = 640.0;
    double height_px = 400.0;
    std::optional<double> x_min{};  ///< fixed axis ranges (data units); automatic when empty
    std::optional<double> x_max{};
    std::optional<double> y_min{};
    std::optional<double> y_max{};
    bool equal_aspect = false;  ///< same scale on both axes (e.g. a trajectory)
    bool y_from_zero = false;   ///< include y = 0 in the automatic range
    std::string id{};           ///< id attribute of the <svg> element (may be empty)
  };

  explicit Plot(Options options);

  /// A polyline through (x[i], y[i]); non-finite points break the line.
  void line(const std::string& name, const std::vector<double>& x, const std::vector<double>& y,
            const std::string& stroke, bool dashed = false);
  /// Markers at (x[i], y[i]) with error bars y +- y_err[i] when y_err is not empty.
  void points(const std::string& name, const std::vector<double>& x, const std::vector<double>& y,
              const std::vector<double>& y_err, const std::string& fill);
  /// A shaded region between y_low(x) and y_high(x); a non-finite value breaks it.
  void band(const std::string& name, const std::vector<double>& x, const std::vector<double>& y_low,
            const std::vector<double>& y_high, const std::string& fill);
  /// Bars: counts[i] over [edges[i], edges[i+1]] (edges.size() == counts.size() + 1).
  void histogram(const std::string& name, const std::vector<double>& edges,
                 const std::vector<double>& counts, const std::string& fill);
  /// A vertical line at x (e.g. a mean or a percentile).
  void vline(const std::string& name, double x, const std::string& stroke, bool dashed = true);
  /// A shaded span over [x_start, x_end] of the data area's full height with its name
  /// written inside it, down from its top (e.g. a flight phase); not in the legend.
  void span(const std::string& name, double x_start, double x_end, const std::string& fill);

  /// The SVG document (an <svg> element with xmlns, no XML prolog).
  std::string svg() const;

 private:
  enum class Kind { kLine, kPoints, kBand, kBars, kVLine, kSpan };
  struct Series {
    Kind kind = Kind::kLine;
    std::string name;
    std::string color;
    bool dashed = false;
    std::vector<double> x, y, y_low, y_high;
  };
  struct Frame;
  Frame frame() const;
  std::string axes_svg(const Frame& frame) const;
  std::string series_svg(const Series& series, const Frame& frame) const;
  std::string band_svg(const Series& series, const Frame& frame) const;
  std::string legend_svg(const Frame& frame) const;

  Options options_;
  std::vector<Series> series_;
};

/// Bin `values` into `bins` equal bins over [min, max] of the values (one bin of
/// width 1 around a constant sample). Returns edges (bins + 1) and counts (bins).
struct Histogram {
  std::vector<double> edges;
  std::vector<double> counts;
};
Histogram make_histogram(const std::vector<double>& values, int bins);

}  // namespace sitfly::report
