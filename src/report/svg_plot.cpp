#include "report/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "common/number_format.hpp"

namespace sitfly::report {
namespace {

constexpr double kLeft = 72.0;  // room for the y tick labels and the y label
constexpr double kRight = 16.0;
constexpr double kTop = 34.0;     // room for the title
constexpr double kBottom = 50.0;  // room for the x tick labels and the x label
constexpr std::size_t kMaxLinePoints = 1500;

std::string px(double v) {
  return fmt::format("{:.2f}", v);
}

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (std::isfinite(v)) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  bool empty() const { return lo > hi; }
};

}  // namespace

std::string color(int index) {
  static const char* const kPalette[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                         "#E69F00", "#56B4E9", "#000000", "#F0E442"};
  const int n = static_cast<int>(std::size(kPalette));
  return kPalette[((index % n) + n) % n];
}

std::vector<double> nice_ticks(double lo, double hi, int target) {
  if (!(hi > lo)) {
    lo -= 0.5;
    hi += 0.5;
  }
  const double raw = (hi - lo) / std::max(target, 1);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude * 10.0;
  for (const double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    if (m * magnitude >= raw) {
      step = m * magnitude;
      break;
    }
  }
  const double first = std::floor(lo / step + 1e-9) * step;
  const double last = std::ceil(hi / step - 1e-9) * step;
  std::vector<double> ticks;
  const auto n = static_cast<long>(std::llround((last - first) / step));
  for (long i = 0; i <= n; ++i) {
    double t = first + static_cast<double>(i) * step;
    if (std::abs(t) < step * 1e-9) {
      t = 0.0;
    }
    ticks.push_back(t);
  }
  return ticks;
}

std::string tick_label(double value) {
  return format_double(value, 6);
}

Plot::Plot(Options options) : options_(std::move(options)) {}

void Plot::line(const std::string& name, const std::vector<double>& x, const std::vector<double>& y,
                const std::string& stroke, bool dashed) {
  series_.push_back({Kind::kLine, name, stroke, dashed, x, y, {}, {}});
}

void Plot::points(const std::string& name, const std::vector<double>& x,
                  const std::vector<double>& y, const std::vector<double>& y_err,
                  const std::string& fill) {
  Series s{Kind::kPoints, name, fill, false, x, y, {}, {}};
  if (!y_err.empty()) {
    for (std::size_t i = 0; i < y.size() && i < y_err.size(); ++i) {
      s.y_low.push_back(y[i] - y_err[i]);
      s.y_high.push_back(y[i] + y_err[i]);
    }
  }
  series_.push_back(std::move(s));
}

void Plot::band(const std::string& name, const std::vector<double>& x,
                const std::vector<double>& y_low, const std::vector<double>& y_high,
                const std::string& fill) {
  series_.push_back({Kind::kBand, name, fill, false, x, {}, y_low, y_high});
}

void Plot::histogram(const std::string& name, const std::vector<double>& edges,
                     const std::vector<double>& counts, const std::string& fill) {
  series_.push_back({Kind::kBars, name, fill, false, edges, counts, {}, {}});
}

void Plot::vline(const std::string& name, double x, const std::string& stroke, bool dashed) {
  series_.push_back({Kind::kVLine, name, stroke, dashed, {x}, {}, {}, {}});
}

void Plot::span(const std::string& name, double x_start, double x_end, const std::string& fill) {
  series_.push_back({Kind::kSpan, name, fill, false, {x_start, x_end}, {}, {}, {}});
}

/// The data area of a figure: its pixel box, its data ranges and its ticks.
struct Plot::Frame {
  double width = 0.0, height = 0.0, area_w = 0.0, area_h = 0.0;
  double x0 = 0.0, x1 = 1.0, y0 = 0.0, y1 = 1.0;
  std::vector<double> xt, yt;
  std::string clip;
  double X(double v) const { return kLeft + (v - x0) / (x1 - x0) * area_w; }
  double Y(double v) const { return kTop + (y1 - v) / (y1 - y0) * area_h; }
};

Plot::Frame Plot::frame() const {
  Frame f;
  f.width = options_.width_px;
  f.height = options_.height_px;
  f.area_w = f.width - kLeft - kRight;
  f.area_h = f.height - kTop - kBottom;
  const double area_w = f.area_w;
  const double area_h = f.area_h;
  Range rx;
  Range ry;
  for (const auto& s : series_) {
    for (const double v : s.x) {
      rx.add(v);
    }
    for (const auto* values : {&s.y, &s.y_low, &s.y_high}) {
      for (const double v : *values) {
        ry.add(v);
      }
    }
    if (s.kind == Kind::kBars) {
      ry.add(0.0);
    }
  }
  if (options_.y_from_zero) {
    ry.add(0.0);
  }
  if (rx.empty()) {
    rx = {0.0, 1.0};
  }
  if (ry.empty()) {
    ry = {0.0, 1.0};
  }
  std::vector<double> xt =
      nice_ticks(options_.x_min.value_or(rx.lo), options_.x_max.value_or(rx.hi));
  std::vector<double> yt =
      nice_ticks(options_.y_min.value_or(ry.lo), options_.y_max.value_or(ry.hi));
  double& x0 = f.x0;
  double& x1 = f.x1;
  double& y0 = f.y0;
  double& y1 = f.y1;
  x0 = options_.x_min.value_or(xt.front());
  x1 = options_.x_max.value_or(xt.back());
  y0 = options_.y_min.value_or(yt.front());
  y1 = options_.y_max.value_or(yt.back());
  if (options_.equal_aspect) {
    // One scale for both axes (px per data unit): widen the tighter axis about its centre.
    const double scale = std::min(area_w / (x1 - x0), area_h / (y1 - y0));
    const double cx = 0.5 * (x0 + x1);
    const double cy = 0.5 * (y0 + y1);
    x0 = cx - 0.5 * area_w / scale;
    x1 = cx + 0.5 * area_w / scale;
    y0 = cy - 0.5 * area_h / scale;
    y1 = cy + 0.5 * area_h / scale;
    xt = nice_ticks(x0, x1);
    yt = nice_ticks(y0, y1);
  }
  f.xt = std::move(xt);
  f.yt = std::move(yt);
  f.clip = (options_.id.empty() ? std::string("plot") : options_.id) + "-clip";
  return f;
}

std::string Plot::axes_svg(const Frame& f) const {
  const double width = f.width;
  const double height = f.height;
  const double area_w = f.area_w;
  const double area_h = f.area_h;
  const double x0 = f.x0, x1 = f.x1, y0 = f.y0, y1 = f.y1;
  const std::vector<double>& xt = f.xt;
  const std::vector<double>& yt = f.yt;
  const std::string& clip = f.clip;
  const auto X = [&f](double v) { return f.X(v); };
  const auto Y = [&f](double v) { return f.Y(v); };
  std::string o;
  o += fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\"{} width=\"{}\" height=\"{}\" "
      "viewBox=\"0 0 {} {}\" font-family=\"sans-serif\" font-size=\"12\">\n",
      options_.id.empty() ? "" : " id=\"" + xml_escape(options_.id) + "\"", px(width), px(height),
      px(width), px(height));
  o += fmt::format("<title>{}</title>\n", xml_escape(options_.title));
  o += fmt::format(
      "<defs><clipPath id=\"{}\"><rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\"/>"
      "</clipPath></defs>\n",
      clip, px(kLeft), px(kTop), px(area_w), px(area_h));
  o += fmt::format("<rect x=\"0\" y=\"0\" width=\"{}\" height=\"{}\" fill=\"#ffffff\"/>\n",
                   px(width), px(height));
  o += fmt::format(
      "<text x=\"{}\" y=\"20\" text-anchor=\"middle\" font-size=\"14\" "
      "font-weight=\"bold\">{}</text>\n",
      px(kLeft + 0.5 * area_w), xml_escape(options_.title));
  // Grid and ticks.
  o += "<g class=\"axes\" stroke=\"#dddddd\" stroke-width=\"1\">\n";
  for (const double t : xt) {
    if (t >= x0 - 1e-12 * std::abs(x1 - x0) && t <= x1 + 1e-12 * std::abs(x1 - x0)) {
      o += fmt::format("<line x1=\"{0}\" y1=\"{1}\" x2=\"{0}\" y2=\"{2}\"/>\n", px(X(t)), px(kTop),
                       px(kTop + area_h));
    }
  }
  for (const double t : yt) {
    if (t >= y0 - 1e-12 * std::abs(y1 - y0) && t <= y1 + 1e-12 * std::abs(y1 - y0)) {
      o += fmt::format("<line x1=\"{1}\" y1=\"{0}\" x2=\"{2}\" y2=\"{0}\"/>\n", px(Y(t)), px(kLeft),
                       px(kLeft + area_w));
    }
  }
  o += "</g>\n<g class=\"ticks\" fill=\"#333333\">\n";
  for (const double t : xt) {
    if (t >= x0 - 1e-12 * std::abs(x1 - x0) && t <= x1 + 1e-12 * std::abs(x1 - x0)) {
      o += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n", px(X(t)),
                       px(kTop + area_h + 16.0), tick_label(t));
    }
  }
  for (const double t : yt) {
    if (t >= y0 - 1e-12 * std::abs(y1 - y0) && t <= y1 + 1e-12 * std::abs(y1 - y0)) {
      o += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"end\">{}</text>\n", px(kLeft - 6.0),
                       px(Y(t) + 4.0), tick_label(t));
    }
  }
  o += "</g>\n";
  o += fmt::format("<text class=\"xlabel\" x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n",
                   px(kLeft + 0.5 * area_w), px(height - 10.0), xml_escape(options_.x_label));
  o += fmt::format(
      "<text class=\"ylabel\" x=\"16\" y=\"{0}\" text-anchor=\"middle\" "
      "transform=\"rotate(-90 16 {0})\">{1}</text>\n",
      px(kTop + 0.5 * area_h), xml_escape(options_.y_label));

  return o;
}

/// A band: one polygon per run of finite points (a band is not defined where a value is
/// NaN).
std::string Plot::band_svg(const Series& s, const Frame& f) const {
  const auto X = [&f](double v) { return f.X(v); };
  const auto Y = [&f](double v) { return f.Y(v); };
  const std::string name = xml_escape(s.name);
  std::string o;
  const auto finite = [&s](std::size_t i) {
    return std::isfinite(s.x[i]) && std::isfinite(s.y_low[i]) && std::isfinite(s.y_high[i]);
  };
  std::size_t i = 0;
  do {
    while (i < s.x.size() && !finite(i)) {
      ++i;
    }
    std::size_t end = i;
    while (end < s.x.size() && finite(end)) {
      ++end;
    }
    if (end > i || s.x.empty()) {
      std::string pts;
      for (std::size_t k = i; k < end; ++k) {
        pts += px(X(s.x[k])) + "," + px(Y(s.y_high[k])) + " ";
      }
      for (std::size_t k = end; k-- > i;) {
        pts += px(X(s.x[k])) + "," + px(Y(s.y_low[k])) + " ";
      }
      if (!pts.empty()) {
        pts.pop_back();
      }
      o += fmt::format(
          "<polygon class=\"band\" data-name=\"{}\" fill=\"{}\" fill-opacity=\"0.2\" "
          "stroke=\"none\" points=\"{}\"/>\n",
          name, s.color, pts);
    }
    i = end;
  } while (i < s.x.size());
  return o;
}

std::string Plot::series_svg(const Series& s, const Frame& f) const {
  const double area_h = f.area_h;
  const auto X = [&f](double v) { return f.X(v); };
  const auto Y = [&f](double v) { return f.Y(v); };
  const std::string name = xml_escape(s.name);
  std::string o;
  switch (s.kind) {
    case Kind::kBand:
      o += band_svg(s, f);
      break;
    case Kind::kLine: {
      const std::size_t stride = s.x.size() / kMaxLinePoints + 1;
      std::string pts;
      const auto flush = [&] {
        if (!pts.empty()) {
          pts.pop_back();
          o += fmt::format(
              "<polyline class=\"line\" data-name=\"{}\" fill=\"none\" "
              "stroke=\"{}\" stroke-width=\"2\"{} points=\"{}\"/>\n",
              name, s.color, s.dashed ? " stroke-dasharray=\"6 4\"" : "", pts);
          pts.clear();
        }
      };
      for (std::size_t i = 0; i < s.x.size(); ++i) {
        if (i % stride != 0 && i + 1 != s.x.size()) {
          continue;
        }
        if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
          flush();
          continue;
        }
        pts += px(X(s.x[i])) + "," + px(Y(s.y[i])) + " ";
      }
      flush();
      break;
    }
    case Kind::kPoints: {
      o += fmt::format("<g class=\"points\" data-name=\"{}\" fill=\"{}\" stroke=\"{}\">\n", name,
                       s.color, s.color);
      for (std::size_t i = 0; i < s.x.size(); ++i) {
        if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
          continue;
        }
        if (i < s.y_low.size()) {
          o += fmt::format("<line x1=\"{0}\" y1=\"{1}\" x2=\"{0}\" y2=\"{2}\"/>\n", px(X(s.x[i])),
                           px(Y(s.y_low[i])), px(Y(s.y_high[i])));
        }
        o +=
            fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"3\" data-x=\"{}\" data-y=\"{}\"/>\n",
                        px(X(s.x[i])), px(Y(s.y[i])), format_double(s.x[i]), format_double(s.y[i]));
      }
      o += "</g>\n";
      break;
    }
    case Kind::kBars: {
      o += fmt::format(
          "<g class=\"bars\" data-name=\"{}\" fill=\"{}\" fill-opacity=\"0.7\" "
          "stroke=\"#ffffff\">\n",
          name, s.color);
      for (std::size_t i = 0; i + 1 < s.x.size() && i < s.y.size(); ++i) {
        const double top = Y(std::max(s.y[i], 0.0));
        o += fmt::format(
            "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" data-x=\"{}\" "
            "data-count=\"{}\"/>\n",
            px(X(s.x[i])), px(top), px(X(s.x[i + 1]) - X(s.x[i])), px(Y(0.0) - top),
            format_double(s.x[i]), format_double(s.y[i]));
      }
      o += "</g>\n";
      break;
    }
    case Kind::kSpan: {
      const double left = f.X(s.x[0]);
      o += fmt::format(
          "<g class=\"span\" data-name=\"{0}\" data-x0=\"{1}\" data-x1=\"{2}\">\n"
          "<rect x=\"{3}\" y=\"{4}\" width=\"{5}\" height=\"{6}\" fill=\"{7}\" "
          "fill-opacity=\"0.12\" stroke=\"none\"/>\n"
          "<text x=\"{8}\" y=\"{9}\" font-size=\"10\" fill=\"#333333\" "
          "transform=\"rotate(90 {8} {9})\">{0}</text>\n</g>\n",
          name, format_double(s.x[0]), format_double(s.x[1]), px(left), px(kTop),
          px(f.X(s.x[1]) - left), px(area_h), s.color, px(left + 3.0), px(kTop + 4.0));
      break;
    }
    case Kind::kVLine:
      o += fmt::format(
          "<line class=\"vline\" data-name=\"{0}\" data-x=\"{1}\" x1=\"{2}\" y1=\"{3}\" "
          "x2=\"{2}\" y2=\"{4}\" stroke=\"{5}\" stroke-width=\"1.5\"{6}/>\n",
          name, format_double(s.x[0]), px(X(s.x[0])), px(kTop), px(kTop + area_h), s.color,
          s.dashed ? " stroke-dasharray=\"4 3\"" : "");
      break;
  }
  return o;
}

std::string Plot::legend_svg(const Frame& f) const {
  const double area_w = f.area_w;
  std::string o;
  // Legend, top right inside the data area.
  std::vector<const Series*> named;
  for (const auto& s : series_) {
    if (!s.name.empty() && s.kind != Kind::kSpan) {
      named.push_back(&s);
    }
  }
  if (!named.empty()) {
    std::size_t longest = 0;
    for (const auto* s : named) {
      longest = std::max(longest, s->name.size());
    }
    const double box_w = 34.0 + 6.5 * static_cast<double>(longest);
    const double box_h = 8.0 + 16.0 * static_cast<double>(named.size());
    const double bx = kLeft + area_w - box_w - 6.0;
    const double by = kTop + 6.0;
    o += fmt::format(
        "<g class=\"legend\">\n<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" "
        "fill=\"#ffffff\" fill-opacity=\"0.85\" stroke=\"#999999\"/>\n",
        px(bx), px(by), px(box_w), px(box_h));
    for (std::size_t i = 0; i < named.size(); ++i) {
      const auto& s = *named[i];
      const double yy = by + 12.0 + 16.0 * static_cast<double>(i);
      if (s.kind == Kind::kPoints) {
        o += fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"3\" fill=\"{}\"/>\n", px(bx + 14.0),
                         px(yy), s.color);
      } else if (s.kind == Kind::kBand || s.kind == Kind::kBars) {
        o += fmt::format(
            "<rect x=\"{}\" y=\"{}\" width=\"16\" height=\"8\" fill=\"{}\" "
            "fill-opacity=\"0.4\"/>\n",
            px(bx + 6.0), px(yy - 4.0), s.color);
      } else {
        o += fmt::format(
            "<line x1=\"{0}\" y1=\"{2}\" x2=\"{1}\" y2=\"{2}\" stroke=\"{3}\" "
            "stroke-width=\"2\"{4}/>\n",
            px(bx + 6.0), px(bx + 22.0), px(yy), s.color,
            s.dashed ? " stroke-dasharray=\"6 4\"" : "");
      }
      o += fmt::format("<text x=\"{}\" y=\"{}\">{}</text>\n", px(bx + 28.0), px(yy + 4.0),
                       xml_escape(s.name));
    }
    o += "</g>\n";
  }
  return o;
}

std::string Plot::svg() const {
  const Frame f = frame();
  std::string o = axes_svg(f);
  // Series, clipped to the data area.
  o += fmt::format("<g clip-path=\"url(#{})\">\n", f.clip);
  for (const auto& s : series_) {
    o += series_svg(s, f);
  }
  o += "</g>\n";
  o += fmt::format(
      "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" "
      "stroke=\"#333333\"/>\n",
      px(kLeft), px(kTop), px(f.area_w), px(f.area_h));
  o += legend_svg(f);
  o += "</svg>\n";
  return o;
}

Histogram make_histogram(const std::vector<double>& values, int bins) {
  Histogram h;
  bins = std::max(bins, 1);
  Range r;
  for (const double v : values) {
    r.add(v);
  }
  if (r.empty()) {
    r = {0.0, 1.0};
  }
  if (!(r.hi > r.lo)) {
    r = {r.lo - 0.5, r.hi + 0.5};
  }
  const double width = (r.hi - r.lo) / bins;
  for (int i = 0; i <= bins; ++i) {
    h.edges.push_back(i == bins ? r.hi : r.lo + width * i);
  }
  h.counts.assign(static_cast<std::size_t>(bins), 0.0);
  for (const double v : values) {
    if (!std::isfinite(v)) {
      continue;
    }
    auto k = static_cast<int>(std::floor((v - r.lo) / width));
    k = std::clamp(k, 0, bins - 1);
    h.counts[static_cast<std::size_t>(k)] += 1.0;
  }
  return h;
}

}  // namespace sitfly::report
