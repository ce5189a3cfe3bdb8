#pragma once
// Minimal SVG plots for the main job's outputs: a CoM path over polygons (top or side view) and
// stacked time series with vertical markers (stance switches). No dependency beyond the STL.

#include <array>
#include <string>
#include <vector>

namespace polystance::cli {

using Point2 = std::array<double, 2>;

struct PathPlot {
  std::string title, x_label, y_label;
  std::vector<std::vector<Point2>> polygons;  ///< filled lightly, one colour per index
  std::vector<std::string> polygon_labels;    ///< legend entries (may be empty)
  std::vector<Point2> path;                   ///< the CoM path, drawn on top
};

struct TimeSeries {
  std::string label;                          ///< panel title, e.g. "c [m]"
  std::array<std::vector<double>, 3> values;  ///< x, y, z components
};

struct TimePlot {
  std::string title;
  std::vector<double> time;
  std::vector<TimeSeries> panels;
  std::vector<double> markers;  ///< vertical lines (stance switches) [s]
};

std::string RenderSvg(const PathPlot& plot);
std::string RenderSvg(const TimePlot& plot);

/// The 2D convex hull (Andrew's monotone chain), counter-clockwise; fewer than 3 points are returned
/// as given. Used to draw the projection of a polyhedron onto a plane.
std::vector<Point2> ConvexHull2(std::vector<Point2> points);

}  // namespace polystance::cli
