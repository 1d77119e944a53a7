#pragma once
/// \file scene_pictures.h
/// The pictures of a run's world: one video frame at a time t, and the thesis-style
/// still of the whole plan (plan.png). Both are plain Pictures for the GL painter.

#include "fleetbed/renders/picture.h"
#include "fleetbed/renders/scene_data.h"
#include "fleetbed/renders/view.h"

namespace fleetbed::renders {

/// The frame at time `t` (s): walls, obstacles, each plan as a polyline with waypoints
/// coloured by time and rings on turning-radius violations, the executed trail up to t,
/// each vehicle's body with heading mark and wheels at its steering angle, where its plan
/// says it should be, collision markers of events up to t (flashing for a second after
/// they happen), vehicle names, time stamp, scale bar and legend.
Picture build_frame_picture(const SceneData& scene, const View& view, double t);

/// The still of the whole run: obstacles, start and goal markers, plans with waypoints
/// coloured by time, violation rings, executed paths, every collision, scale bar, legend.
Picture build_plan_figure(const SceneData& scene, const View& view);

/// What a scene's pictures show: scenario_extent() (the bounds of a walled world, else the
/// obstacles and the footprints at start and goal) grown to hold every plan waypoint and
/// every trace sample with the vehicle's bounding radius, and every collision point. A plan
/// that leaves the scenario's extent (a detour round an obstacle of an unwalled world) is
/// therefore never clipped.
Bounds scene_extent(const SceneData& scene);

/// The view of a scene for frames (or, with `figure`, the plan figure) of `width` x
/// `height` px: scene_extent() with `margin`, fitted beside a legend column at the
/// right edge when the column takes at most a third of the width, else the whole frame
/// with only a time stamp and a scale bar in the corners.
View scene_view(const SceneData& scene, int width, int height, double margin, bool figure = false);

/// Size multiplier of lines and text for a view: max(1, round(height / 360)), so 1 for
/// small frames, 2 at 720p, 3 at 1080p.
float ui_scale(const View& view);

}  // namespace fleetbed::renders
