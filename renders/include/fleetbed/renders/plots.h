#pragma once
/// \file plots.h
/// Line plots drawn by the same renderer as the scene: axes with ticks and labels, a
/// linear or logarithmic y axis, dashed reference lines, a legend. Used for the planner's
/// convergence and the plans' curvature.

#include "fleetbed/plan/plan_result.h"
#include "fleetbed/renders/picture.h"
#include "fleetbed/renders/scene_data.h"

#include <string>
#include <vector>

namespace fleetbed::renders {

/// One line of a plot: data points (x, y), drawn solid or dashed.
struct PlotSeries {
  std::string label;  ///< in the legend; empty: not listed
  Color color;
  std::vector<Vec2> points;
  bool dashed = false;
};

/// A whole plot. Axis ranges cover every series (positive y only on a log axis).
struct PlotSpec {
  std::string title;
  std::string x_label;
  std::string y_label;
  bool log_y = false;
  std::vector<PlotSeries> series;
};

/// The plot as a Picture of `width` x `height` px (overlay layer only).
Picture build_plot_picture(const PlotSpec& plot, int width, int height);

/// ||grad U|| against iteration on a log axis with the stopping threshold
/// `grad_tolerance` as a dashed line.
PlotSpec convergence_plot(const std::vector<IterationRecord>& history, double grad_tolerance);

/// Each vehicle's |plan curvature| (1/m) against arc length (m) with its kappa_max as a
/// dashed line in the vehicle's colour (none for point vehicles).
PlotSpec curvature_plot(const SceneData& scene);

}  // namespace fleetbed::renders
