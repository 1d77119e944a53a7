#pragma once
// Pixel-space parts of the scene pictures: vehicle labels, and the side column with
// title, time stamp, legend, time colour bar and scale bar (or, when the frame is too
// small for a column, just a time stamp and a scale bar in the corners).

#include "fleetbed/renders/picture.h"
#include "fleetbed/renders/scene_data.h"
#include "fleetbed/renders/view.h"

#include <string>

namespace fleetbed::renders::detail {

/// Width of the legend column (px) for a scene at size multiplier `ui`.
double legend_column_width(const SceneData& scene, bool figure, float ui);

/// Vehicle names beside their bodies.
void add_vehicle_labels(const SceneData& scene, const View& view, double t, float ui,
                        Picture& picture);

/// The legend column in view.reserved_right (title, time stamp at `t` unless `figure`,
/// vehicles, symbols, time colour bar with a cursor at t, scale bar), or the corner time
/// stamp and scale bar when nothing is reserved.
void add_overlay(const SceneData& scene, const View& view, const std::string& title, bool figure,
                 double t, float ui, Picture& picture);

}  // namespace fleetbed::renders::detail
