#pragma once
/// \file view.h
/// The top-down orthographic view: which part of the world a frame shows and how world
/// points map to pixels.

#include "fleetbed/core/geometry.h"
#include "fleetbed/renders/picture.h"
#include "fleetbed/scenario/scenario.h"

namespace fleetbed::renders {

/// A view of `width` x `height` pixels centred on `center` at `pixels_per_metre`. The
/// same scale on both axes: the aspect ratio of the world is preserved.
struct View {
  int width = 0;               ///< px
  int height = 0;              ///< px
  Vec2 center = Vec2::Zero();  ///< m, world point at the frame's centre
  double pixels_per_metre = 1.0;
  double reserved_right = 0.0;  ///< px at the right edge kept clear of the world (legend column)

  /// The world rectangle shown, as the projection window.
  WorldWindow window() const;
  /// Pixel position of a world point: x to the right, y down from the top-left corner,
  /// pixel (c, r) covering [c, c + 1) x [r, r + 1).
  Vec2 to_pixel(const Vec2& world) const;
  /// World position of a pixel position (inverse of to_pixel).
  Vec2 to_world(const Vec2& pixel) const;
  /// Metres spanned by `pixels`.
  double metres(double pixels) const { return pixels / pixels_per_metre; }
};

/// The part of the world a scenario occupies: its bounds when it has walls, otherwise
/// the extent of its obstacles and of every vehicle's footprint circle at start and goal.
Bounds scenario_extent(const Scenario& scenario);

/// The view that shows `extent` plus `margin` (a share of its larger side) on every side,
/// centred in the frame minus `reserved_right` pixels at its right edge, as large as fits.
/// An empty extent gets a 1 m one.
View fit_view(const Bounds& extent, int width, int height, double margin,
              double reserved_right = 0.0);

}  // namespace fleetbed::renders
