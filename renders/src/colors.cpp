#include "fleetbed/renders/colors.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace fleetbed::renders {
namespace {

std::uint8_t to_byte(double v) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 255.0)));
}

Color mix(const Color& a, const Color& b, double f) {
  return {to_byte(a.r + (b.r - a.r) * f), to_byte(a.g + (b.g - a.g) * f),
          to_byte(a.b + (b.b - a.b) * f), a.a};
}

// HSV with s, v in [0, 1] and h in turns.
Color hsv(double h, double s, double v) {
  h = (h - std::floor(h)) * 6.0;
  const int sector = static_cast<int>(h) % 6;
  const double f = h - std::floor(h);
  const double p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  double r = v, g = t, b = p;
  switch (sector) {
    case 0:
      r = v;
      g = t;
      b = p;
      break;
    case 1:
      r = q;
      g = v;
      b = p;
      break;
    case 2:
      r = p;
      g = v;
      b = t;
      break;
    case 3:
      r = p;
      g = q;
      b = v;
      break;
    case 4:
      r = t;
      g = p;
      b = v;
      break;
    default:
      r = v;
      g = p;
      b = q;
      break;
  }
  return {to_byte(255 * r), to_byte(255 * g), to_byte(255 * b), 255};
}

}  // namespace

Color vehicle_color(std::size_t index) {
  static constexpr std::array<Color, 10> kFirst{{{31, 119, 180, 255},
                                                 {255, 127, 14, 255},
                                                 {44, 160, 44, 255},
                                                 {148, 103, 189, 255},
                                                 {23, 190, 207, 255},
                                                 {140, 86, 75, 255},
                                                 {227, 119, 194, 255},
                                                 {188, 189, 34, 255},
                                                 {0, 60, 140, 255},
                                                 {0, 128, 110, 255}}};
  if (index < kFirst.size()) return kFirst[index];
  const double golden = 0.6180339887498949;
  return hsv(0.11 + golden * static_cast<double>(index), 0.75, 0.8);
}

Color time_color(double fraction) {
  // Viridis sampled at nine points, linear in between.
  static constexpr std::array<Color, 9> kViridis{{{68, 1, 84, 255},
                                                  {71, 44, 122, 255},
                                                  {59, 81, 139, 255},
                                                  {44, 113, 142, 255},
                                                  {33, 144, 141, 255},
                                                  {39, 173, 129, 255},
                                                  {92, 200, 99, 255},
                                                  {170, 220, 50, 255},
                                                  {253, 231, 37, 255}}};
  if (!std::isfinite(fraction)) fraction = 0.0;
  const double u = std::clamp(fraction, 0.0, 1.0) * static_cast<double>(kViridis.size() - 1);
  const size_t k = std::min(static_cast<size_t>(u), kViridis.size() - 2);
  return mix(kViridis[k], kViridis[k + 1], u - static_cast<double>(k));
}

Color lighten(const Color& c, double amount) { return mix(c, {255, 255, 255, c.a}, amount); }
Color darken(const Color& c, double amount) { return mix(c, {0, 0, 0, c.a}, amount); }
Color with_alpha(const Color& c, std::uint8_t a) { return {c.r, c.g, c.b, a}; }

}  // namespace fleetbed::renders
