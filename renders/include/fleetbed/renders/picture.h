#pragma once
/// \file picture.h
/// A picture as plain data: coloured shapes in world coordinates (metres, y up) and an
/// overlay in pixel coordinates (y down, origin at the top-left corner, as in the PNG).
/// Scene and plot builders produce a Picture; the GL painter draws it. Nothing here
/// touches GL, so pictures can be tested and compared without a context.

#include <cstdint>
#include <string>
#include <vector>

namespace fleetbed::renders {

/// An 8-bit sRGB colour with alpha (255 = opaque).
struct Color {
  std::uint8_t r = 0;
  std::uint8_t g = 0;
  std::uint8_t b = 0;
  std::uint8_t a = 255;

  bool operator==(const Color& o) const { return r == o.r && g == o.g && b == o.b && a == o.a; }
  bool operator!=(const Color& o) const { return !(*this == o); }
};

/// A point of a shape: metres in the world layer, pixels in the overlay layer.
struct Point2 {
  float x = 0.0f;
  float y = 0.0f;
};

/// How a shape's points are drawn.
enum class ShapeType {
  fill,        ///< convex polygon, filled
  triangles,   ///< independent filled triangles, 3 points each
  line_strip,  ///< open polyline of `line_width` pixels
  line_loop,   ///< closed polyline of `line_width` pixels
  lines,       ///< independent segments, 2 points each
  text,        ///< `text` with its top-left corner at points[0]: capitals 7 px x `text_scale` high
};

/// One coloured shape.
struct Shape {
  ShapeType type = ShapeType::fill;
  Color color;
  float line_width = 1.0f;  ///< px, for line types
  float text_scale = 1.0f;  ///< for text: glyph size multiplier
  std::vector<Point2> points;
  std::string text;
};

/// The world region shown by a picture: the orthographic projection's window, metres.
struct WorldWindow {
  double left = 0.0;
  double right = 1.0;
  double bottom = 0.0;
  double top = 1.0;
};

/// Everything to draw in one image, in drawing order (world shapes first, then overlay).
struct Picture {
  int width = 0;   ///< px
  int height = 0;  ///< px
  Color background{255, 255, 255, 255};
  WorldWindow window;
  std::vector<Shape> world;    ///< metres, y up
  std::vector<Shape> overlay;  ///< pixels, y down from the top-left corner
};

/// Width and height in pixels of `text` drawn at `scale` in the font text_font_description()
/// names (lines separated by '\n', 12 px x `scale` each).
Point2 text_size_px(const std::string& text, float scale);

/// The font that draws text, found once per process: "TrueType PATH" (anti-aliased,
/// stb_truetype; $FLEETBED_FONT, else DejaVu Sans of fonts-dejavu-core), or "bitmap font
/// (stb_easy_font): WHY" when no TrueType font could be read.
std::string text_font_description();

}  // namespace fleetbed::renders
