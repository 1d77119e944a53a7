#pragma once
/// \file colors.h
/// The renderer's colours, in one place (docs/rendering.md lists them).

#include "fleetbed/renders/picture.h"

#include <cstddef>

namespace fleetbed::renders {

/// Fixed colours of the scene and the plots.
namespace palette {
constexpr Color background{255, 255, 255, 255};
constexpr Color obstacle_fill{128, 128, 136, 255};
constexpr Color obstacle_edge{64, 64, 72, 255};
constexpr Color wall{40, 40, 40, 255};
constexpr Color wheel{25, 25, 25, 255};
constexpr Color heading_mark{255, 255, 255, 255};
constexpr Color collision{220, 0, 0, 255};
constexpr Color violation{255, 0, 200, 255};  ///< turning-radius-violation rings
constexpr Color text{20, 20, 20, 255};
constexpr Color panel{255, 255, 255, 215};  ///< translucent box behind the legend
constexpr Color panel_edge{150, 150, 150, 255};
constexpr Color grid{225, 225, 225, 255};
constexpr Color axis{60, 60, 60, 255};
constexpr Color threshold{220, 0, 0, 255};
}  // namespace palette

/// Colour of vehicle `index`: ten hand-picked colours that avoid the obstacle grey and the
/// collision red, then golden-angle hues for larger fleets.
Color vehicle_color(std::size_t index);

/// The time colour map (viridis: dark purple at 0, yellow at 1) at `fraction` in [0, 1]
/// (clamped). Waypoints are coloured by their time over the longest plan, so the same
/// colour is the same moment for every vehicle.
Color time_color(double fraction);

/// `c` mixed with white by `amount` in [0, 1] (1 = white); alpha kept.
Color lighten(const Color& c, double amount);

/// `c` mixed with black by `amount` in [0, 1] (1 = black); alpha kept.
Color darken(const Color& c, double amount);

/// `c` with alpha `a`.
Color with_alpha(const Color& c, std::uint8_t a);

}  // namespace fleetbed::renders
