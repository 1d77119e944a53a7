#pragma once
// Small constructors of Shapes shared by the picture builders (private to renders).

#include "fleetbed/core/geometry.h"
#include "fleetbed/renders/picture.h"

#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace fleetbed::renders::detail {

inline Point2 pt(const Vec2& v) { return {static_cast<float>(v.x()), static_cast<float>(v.y())}; }
inline Point2 pt(double x, double y) { return {static_cast<float>(x), static_cast<float>(y)}; }

inline Shape make_shape(ShapeType type, const Color& color, std::vector<Point2> points,
                        float line_width = 1.0f) {
  Shape s;
  s.type = type;
  s.color = color;
  s.points = std::move(points);
  s.line_width = line_width;
  return s;
}

inline std::vector<Point2> to_points(const std::vector<Vec2>& vs) {
  std::vector<Point2> out;
  out.reserve(vs.size());
  for (const Vec2& v : vs) out.push_back(pt(v));
  return out;
}

/// `segments` points on a circle, counter-clockwise.
inline std::vector<Point2> circle_points(const Vec2& center, double radius, int segments) {
  std::vector<Point2> out;
  out.reserve(static_cast<size_t>(segments));
  for (int i = 0; i < segments; ++i) {
    const double a = 2.0 * 3.14159265358979323846 * i / segments;
    out.push_back(pt(center.x() + radius * std::cos(a), center.y() + radius * std::sin(a)));
  }
  return out;
}

/// Axis-aligned rectangle [x0, x1] x [y0, y1].
inline std::vector<Point2> rect_points(double x0, double y0, double x1, double y1) {
  return {pt(x0, y0), pt(x1, y0), pt(x1, y1), pt(x0, y1)};
}

inline Shape make_text(const std::string& text, double x, double y, float scale,
                       const Color& color) {
  Shape s;
  s.type = ShapeType::text;
  s.color = color;
  s.text_scale = scale;
  s.text = text;
  s.points = {pt(x, y)};
  return s;
}

/// Dashes along a polyline as independent segments: `dash` on, `gap` off (same units).
inline std::vector<Point2> dashed(const std::vector<Vec2>& polyline, double dash, double gap) {
  std::vector<Point2> out;
  double phase = 0.0;  // distance into the current dash+gap period
  for (size_t i = 0; i + 1 < polyline.size(); ++i) {
    const Vec2 a = polyline[i], b = polyline[i + 1];
    const double len = (b - a).norm();
    if (len <= 0.0) continue;
    const Vec2 dir = (b - a) / len;
    double s = 0.0;
    while (s < len) {
      const double period = dash + gap;
      const bool on = phase < dash;
      const double step = std::min(len - s, on ? dash - phase : period - phase);
      if (on) {
        out.push_back(pt(a + dir * s));
        out.push_back(pt(a + dir * (s + step)));
      }
      s += step;
      phase += step;
      if (phase >= period - 1e-12) phase = 0.0;
    }
  }
  return out;
}

}  // namespace fleetbed::renders::detail
