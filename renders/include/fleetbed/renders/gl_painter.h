#pragma once
/// \file gl_painter.h
/// Draws a Picture into the current GL context with the fixed-function pipeline
/// (compatibility profile): orthographic projection of the world window, then the
/// overlay in pixel coordinates. Text in the TrueType font of text_font_description()
/// (textured quads from a glyph atlas), or stb_easy_font's bitmap font without one.

#include "fleetbed/renders/gl_context.h"
#include "fleetbed/renders/picture.h"

#include <string>

namespace fleetbed::renders {

/// Clears the framebuffer of `context` to the picture's background and draws every shape.
/// The picture must have the context's size. Returns false (and fills `error`) on a GL
/// error or a size mismatch; the framebuffer content is then undefined.
bool paint_picture(GlContext& context, const Picture& picture, std::string& error);

}  // namespace fleetbed::renders
