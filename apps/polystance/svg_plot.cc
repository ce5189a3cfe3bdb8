#include "svg_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace polystance::cli {
namespace {

const char* kPalette[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f",
                          "#bcbd22", "#17becf"};
constexpr const char* kComponentColour[3] = {"#d62728", "#2ca02c", "#1f77b4"};  // x, y, z

std::string Num(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", v);
  return buffer;
}

std::string Escape(const std::string& text) {
  std::string out;
  for (char ch : text) {
    if (ch == '<') out += "&lt;";
    else if (ch == '>') out += "&gt;";
    else if (ch == '&') out += "&amp;";
    else out += ch;
  }
  return out;
}

// Maps data coordinates into a pixel rectangle, equal scales on both axes when `equal`.
struct Frame {
  double x0, x1, y0, y1;      // data range
  double left, top, width, height;  // pixels
  double X(double x) const { return left + (x - x0) / (x1 - x0) * width; }
  double Y(double y) const { return top + height - (y - y0) / (y1 - y0) * height; }
};

void Range(const std::vector<double>& values, double& lo, double& hi) {
  for (double v : values)
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
}

void Pad(double& lo, double& hi) {
  if (!(lo <= hi)) lo = 0, hi = 1;
  const double pad = std::max(1e-9, 0.05 * (hi - lo));
  lo -= pad;
  hi += pad;
}

void Axes(std::ostringstream& svg, const Frame& f, const std::string& x_label, const std::string& y_label) {
  svg << "<rect x='" << f.left << "' y='" << f.top << "' width='" << f.width << "' height='" << f.height
      << "' fill='none' stroke='#444'/>\n";
  for (int i = 0; i <= 4; ++i) {
    const double x = f.x0 + (f.x1 - f.x0) * i / 4.0, y = f.y0 + (f.y1 - f.y0) * i / 4.0;
    svg << "<text x='" << f.X(x) << "' y='" << f.top + f.height + 14 << "' font-size='10' text-anchor='middle'>"
        << Num(x) << "</text>\n";
    svg << "<text x='" << f.left - 4 << "' y='" << f.Y(y) + 3 << "' font-size='10' text-anchor='end'>" << Num(y)
        << "</text>\n";
  }
  svg << "<text x='" << f.left + f.width / 2 << "' y='" << f.top + f.height + 30
      << "' font-size='12' text-anchor='middle'>" << Escape(x_label) << "</text>\n";
  svg << "<text x='" << f.left - 40 << "' y='" << f.top + f.height / 2 << "' font-size='12' text-anchor='middle' "
      << "transform='rotate(-90 " << f.left - 40 << " " << f.top + f.height / 2 << ")'>" << Escape(y_label) << "</text>\n";
}

}  // namespace

std::vector<Point2> ConvexHull2(std::vector<Point2> p) {
  std::sort(p.begin(), p.end());
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) return p;
  auto cross = [](const Point2& o, const Point2& a, const Point2& b) {
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
  };
  std::vector<Point2> hull(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
    hull[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(hull[k - 2], hull[k - 1], p[i - 1]) <= 0) --k;
    hull[k++] = p[i - 1];
  }
  hull.resize(k - 1);
  return hull;
}

std::string RenderSvg(const PathPlot& plot) {
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  auto extend = [&](const Point2& q) {
    x0 = std::min(x0, q[0]), x1 = std::max(x1, q[0]), y0 = std::min(y0, q[1]), y1 = std::max(y1, q[1]);
  };
  for (const auto& polygon : plot.polygons) for (const auto& q : polygon) extend(q);
  for (const auto& q : plot.path) extend(q);
  Pad(x0, x1);
  Pad(y0, y1);
  // Equal scales: widen the narrower range.
  const double w = 640, h = 480, sx = (x1 - x0) / w, sy = (y1 - y0) / h, s = std::max(sx, sy);
  const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
  const Frame f{cx - 0.5 * s * w, cx + 0.5 * s * w, cy - 0.5 * s * h, cy + 0.5 * s * h, 70, 40, w, h};
  std::ostringstream svg;
  svg << "<svg xmlns='http://www.w3.org/2000/svg' width='" << w + 260 << "' height='" << h + 90
      << "' font-family='sans-serif'>\n<rect width='100%' height='100%' fill='white'/>\n";
  svg << "<text x='" << f.left << "' y='22' font-size='15'>" << Escape(plot.title) << "</text>\n";
  for (std::size_t i = 0; i < plot.polygons.size(); ++i) {
    if (plot.polygons[i].empty()) continue;
    const char* colour = kPalette[i % 10];
    svg << "<polygon points='";
    for (const auto& q : plot.polygons[i]) svg << f.X(q[0]) << "," << f.Y(q[1]) << " ";
    svg << "' fill='" << colour << "' fill-opacity='0.08' stroke='" << colour << "' stroke-width='1'/>\n";
    if (i < plot.polygon_labels.size()) {
      const double ly = f.top + 14 * static_cast<double>(i);
      svg << "<rect x='" << f.left + w + 12 << "' y='" << ly << "' width='10' height='10' fill='" << colour
          << "' fill-opacity='0.4'/><text x='" << f.left + w + 26 << "' y='" << ly + 9 << "' font-size='10'>"
          << Escape(plot.polygon_labels[i]) << "</text>\n";
    }
  }
  if (!plot.path.empty()) {
    svg << "<polyline fill='none' stroke='black' stroke-width='2' points='";
    for (const auto& q : plot.path) svg << f.X(q[0]) << "," << f.Y(q[1]) << " ";
    svg << "'/>\n<circle cx='" << f.X(plot.path.front()[0]) << "' cy='" << f.Y(plot.path.front()[1])
        << "' r='4' fill='green'/><circle cx='" << f.X(plot.path.back()[0]) << "' cy='" << f.Y(plot.path.back()[1])
        << "' r='4' fill='red'/>\n";
  }
  Axes(svg, f, plot.x_label, plot.y_label);
  svg << "</svg>\n";
  return svg.str();
}

std::string RenderSvg(const TimePlot& plot) {
  const double w = 760, panel_h = 170, gap = 50, left = 80, top = 40;
  const double height = top + plot.panels.size() * (panel_h + gap) + 20;
  std::ostringstream svg;
  svg << "<svg xmlns='http://www.w3.org/2000/svg' width='" << w + 120 << "' height='" << height
      << "' font-family='sans-serif'>\n<rect width='100%' height='100%' fill='white'/>\n";
  svg << "<text x='" << left << "' y='22' font-size='15'>" << Escape(plot.title) << "</text>\n";
  double t0 = INFINITY, t1 = -INFINITY;
  Range(plot.time, t0, t1);
  if (!(t0 < t1)) t1 = t0 + 1;
  for (std::size_t p = 0; p < plot.panels.size(); ++p) {
    const TimeSeries& panel = plot.panels[p];
    double y0 = INFINITY, y1 = -INFINITY;
    for (const auto& component : panel.values) Range(component, y0, y1);
    Pad(y0, y1);
    const Frame f{t0, t1, y0, y1, left, top + p * (panel_h + gap), w, panel_h};
    for (double m : plot.markers)
      svg << "<line x1='" << f.X(m) << "' x2='" << f.X(m) << "' y1='" << f.top << "' y2='" << f.top + f.height
          << "' stroke='#999' stroke-dasharray='4,3'/>\n";
    for (int c = 0; c < 3; ++c) {
      const auto& values = panel.values[c];
      svg << "<polyline fill='none' stroke='" << kComponentColour[c] << "' stroke-width='1.5' points='";
      for (std::size_t i = 0; i < values.size() && i < plot.time.size(); ++i)
        svg << f.X(plot.time[i]) << "," << f.Y(values[i]) << " ";
      svg << "'/>\n<text x='" << f.left + f.width + 8 << "' y='" << f.top + 14 * (c + 1) << "' font-size='11' fill='"
          << kComponentColour[c] << "'>" << "xyz"[c] << "</text>\n";
    }
    Axes(svg, f, p + 1 == plot.panels.size() ? "t [s] (dashed: stance switches)" : "", panel.label);
  }
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace polystance::cli
