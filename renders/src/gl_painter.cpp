// Draws Pictures with the fixed-function GL pipeline, and the generic GL helpers of
// gl_context.h (framebuffer read-back, error checks) that every context shares.
#include "fleetbed/renders/gl_painter.h"

#include "text.h"

#include <GL/gl.h>
#include <stb_easy_font.h>

#include <cstring>
#include <map>
#include <vector>

namespace fleetbed::renders {
namespace {

void set_color(const Color& c) { glColor4ub(c.r, c.g, c.b, c.a); }

// Emits the points of a shape with glVertex; `mode` is the GL primitive.
void emit_points(GLenum mode, const std::vector<Point2>& points) {
  glBegin(mode);
  for (const Point2& p : points) glVertex2f(p.x, p.y);
  glEnd();
}

// The glyph atlases' textures of one paint_picture() call (deleted at its end: a texture
// belongs to one context, the atlases to the process).
using AtlasTextures = std::map<const detail::GlyphAtlas*, GLuint>;

GLuint atlas_texture(const detail::GlyphAtlas& atlas, AtlasTextures& textures) {
  auto found = textures.find(&atlas);
  if (found != textures.end()) return found->second;
  GLuint texture = 0;
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_ALPHA, atlas.width, atlas.height, 0, GL_ALPHA, GL_UNSIGNED_BYTE,
               atlas.alpha.data());
  textures.emplace(&atlas, texture);
  return texture;
}

// TrueType text: coverage from the atlas (GL_ALPHA, modulated by the colour) blended over
// the picture, one textured quad per glyph.
void draw_truetype_text(const Shape& shape, AtlasTextures& textures) {
  const detail::TextQuads text =
      detail::layout_truetype(shape.text, shape.points[0].x, shape.points[0].y, shape.text_scale);
  if (!text.atlas || text.quads.empty()) return;
  glEnable(GL_TEXTURE_2D);
  glBindTexture(GL_TEXTURE_2D, atlas_texture(*text.atlas, textures));
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  set_color(shape.color);
  glBegin(GL_QUADS);
  for (size_t i = 0; i + 8 <= text.quads.size(); i += 8) {
    const float* q = text.quads.data() + i;  // x0 y0 x1 y1 s0 t0 s1 t1
    glTexCoord2f(q[4], q[5]);
    glVertex2f(q[0], q[1]);
    glTexCoord2f(q[6], q[5]);
    glVertex2f(q[2], q[1]);
    glTexCoord2f(q[6], q[7]);
    glVertex2f(q[2], q[3]);
    glTexCoord2f(q[4], q[7]);
    glVertex2f(q[0], q[3]);
  }
  glEnd();
  glDisable(GL_TEXTURE_2D);
}

// Bitmap text through stb_easy_font (no TrueType font found): it returns quads in its own
// pixel units (y down), which the modelview matrix places and scales.
void draw_bitmap_text(const Shape& shape, std::vector<char>& scratch) {
  std::vector<char> text(shape.text.begin(), shape.text.end());
  text.push_back('\0');
  scratch.resize(shape.text.size() * 1200 + 64);
  unsigned char color[4] = {shape.color.r, shape.color.g, shape.color.b, shape.color.a};
  const int quads = stb_easy_font_print(0.0f, 0.0f, text.data(), color, scratch.data(),
                                        static_cast<int>(scratch.size()));
  glPushMatrix();
  glTranslatef(shape.points[0].x, shape.points[0].y, 0.0f);
  glScalef(shape.text_scale, shape.text_scale, 1.0f);
  set_color(shape.color);
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(2, GL_FLOAT, 16, scratch.data());  // x, y, z floats + 4 colour bytes
  glDrawArrays(GL_QUADS, 0, quads * 4);
  glDisableClientState(GL_VERTEX_ARRAY);
  glPopMatrix();
}

// Per-call state of the painter: scratch memory and the atlas textures.
struct PaintScratch {
  std::vector<char> bitmap_quads;
  AtlasTextures textures;
};

void draw_text(const Shape& shape, PaintScratch& scratch) {
  if (shape.points.empty() || shape.text.empty()) return;
  if (detail::text_font().truetype)
    draw_truetype_text(shape, scratch.textures);
  else
    draw_bitmap_text(shape, scratch.bitmap_quads);
}

void draw_shapes(const std::vector<Shape>& shapes, PaintScratch& scratch) {
  for (const Shape& shape : shapes) {
    set_color(shape.color);
    switch (shape.type) {
      case ShapeType::fill:
        emit_points(GL_POLYGON, shape.points);
        break;
      case ShapeType::triangles:
        emit_points(GL_TRIANGLES, shape.points);
        break;
      case ShapeType::line_strip:
        glLineWidth(shape.line_width);
        emit_points(GL_LINE_STRIP, shape.points);
        break;
      case ShapeType::line_loop:
        glLineWidth(shape.line_width);
        emit_points(GL_LINE_LOOP, shape.points);
        break;
      case ShapeType::lines:
        glLineWidth(shape.line_width);
        emit_points(GL_LINES, shape.points);
        break;
      case ShapeType::text:
        draw_text(shape, scratch);
        break;
    }
  }
}

}  // namespace

bool paint_picture(GlContext& context, const Picture& picture, std::string& error) {
  if (picture.width != context.width() || picture.height != context.height()) {
    error = "picture of " + std::to_string(picture.width) + "x" + std::to_string(picture.height) +
            " painted into a " + std::to_string(context.width()) + "x" +
            std::to_string(context.height()) + " context";
    return false;
  }
  if (!context.make_current(error)) return false;
  static thread_local PaintScratch scratch;

  // State: no depth, alpha blending, anti-aliased lines; polygons stay crisp so that
  // filled areas keep their exact colour.
  glViewport(0, 0, picture.width, picture.height);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glDisable(GL_DITHER);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glEnable(GL_LINE_SMOOTH);
  glHint(GL_LINE_SMOOTH_HINT, GL_NICEST);
  const Color& bg = picture.background;
  glClearColor(bg.r / 255.0f, bg.g / 255.0f, bg.b / 255.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);

  // World layer: orthographic top-down view of the window, y up.
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(picture.window.left, picture.window.right, picture.window.bottom, picture.window.top,
          -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  draw_shapes(picture.world, scratch);

  // Overlay layer: pixels, y down from the top-left corner.
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, picture.width, picture.height, 0.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  draw_shapes(picture.overlay, scratch);
  for (const auto& entry : scratch.textures) glDeleteTextures(1, &entry.second);
  scratch.textures.clear();

  error = take_gl_errors("paint_picture");
  return error.empty();
}

bool read_framebuffer_rgb(const GlContext& context, std::vector<std::uint8_t>& rgb,
                          std::string& error) {
  const int w = context.width();
  const int h = context.height();
  const size_t row_bytes = static_cast<size_t>(w) * 3;
  rgb.resize(row_bytes * static_cast<size_t>(h));
  glFinish();
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  // Read bottom-up into the buffer, then flip in place: row 0 of `rgb` is the top.
  glReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, rgb.data());
  error = take_gl_errors("glReadPixels");
  if (!error.empty()) return false;
  std::vector<std::uint8_t> row(row_bytes);
  for (int top = 0, bottom = h - 1; top < bottom; ++top, --bottom) {
    std::uint8_t* a = rgb.data() + row_bytes * static_cast<size_t>(top);
    std::uint8_t* b = rgb.data() + row_bytes * static_cast<size_t>(bottom);
    std::memcpy(row.data(), a, row_bytes);
    std::memcpy(a, b, row_bytes);
    std::memcpy(b, row.data(), row_bytes);
  }
  return true;
}

bool GlContext::read_rgb(std::vector<std::uint8_t>& rgb, std::string& error) const {
  return read_framebuffer_rgb(*this, rgb, error);
}

std::string take_gl_errors(const char* where) {
  std::string errors;
  for (int guard = 0; guard < 16; ++guard) {
    const GLenum e = glGetError();
    if (e == GL_NO_ERROR) break;
    const char* name = "unknown GL error";
    switch (e) {
      case GL_INVALID_ENUM:
        name = "GL_INVALID_ENUM";
        break;
      case GL_INVALID_VALUE:
        name = "GL_INVALID_VALUE";
        break;
      case GL_INVALID_OPERATION:
        name = "GL_INVALID_OPERATION";
        break;
      case GL_STACK_OVERFLOW:
        name = "GL_STACK_OVERFLOW";
        break;
      case GL_STACK_UNDERFLOW:
        name = "GL_STACK_UNDERFLOW";
        break;
      case GL_OUT_OF_MEMORY:
        name = "GL_OUT_OF_MEMORY";
        break;
      default:
        break;
    }
    errors += errors.empty() ? std::string(where) + ": " : std::string(", ");
    errors += name;
  }
  return errors;
}

}  // namespace fleetbed::renders
