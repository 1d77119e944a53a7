#pragma once
// Text for the painter (private to renders): the TrueType font found at run time, its glyph
// atlases, and the layout of a string into textured quads. Without a TrueType font the
// painter falls back to stb_easy_font's bitmap font (text_font() says which).

#include "fleetbed/renders/picture.h"

#include <cstdint>
#include <string>
#include <vector>

namespace fleetbed::renders::detail {

/// Layout metrics shared by both fonts, in px at text scale 1 (stb_easy_font's): a line
/// is 12 px high, capitals are 7 px high with their tops at the text's y.
constexpr float kLineHeight = 12.0f;
constexpr float kCapHeight = 7.0f;

/// Which font draws text, found once per process: $FLEETBED_FONT if set, else DejaVu Sans
/// from fonts-dejavu-core at its Debian path (and two other common ones).
struct TextFont {
  bool truetype = false;  ///< false: stb_easy_font's bitmap font
  std::string path;       ///< the .ttf file, when truetype
  std::string note;       ///< why there is no TrueType font (empty when truetype)
};
const TextFont& text_font();

/// The glyphs of printable ASCII (32..126) at one size, packed into one alpha bitmap.
struct GlyphAtlas {
  int width = 0;                     ///< px
  int height = 0;                    ///< px
  std::vector<std::uint8_t> alpha;   ///< width * height coverage values, top row first
  std::vector<unsigned char> chars;  ///< stbtt_packedchar[95], kept opaque here
};

/// A string laid out as textured quads: per glyph x0, y0, x1, y1 (px) and s0, t0, s1, t1.
struct TextQuads {
  const GlyphAtlas* atlas = nullptr;  ///< owned by the process-wide cache; never freed
  std::vector<float> quads;           ///< 8 floats per glyph
};

/// Lays `text` out with its top-left corner at (x, y) at `scale` in the TrueType font.
/// Requires text_font().truetype. Thread-safe.
TextQuads layout_truetype(const std::string& text, float x, float y, float scale);

}  // namespace fleetbed::renders::detail
