// Anti-aliased TrueType text through stb_truetype, with stb_easy_font's metrics as the
// fallback: the font file is found at run time, its glyphs are packed once per size.
#include "text.h"

// The one translation unit that holds stb_truetype's implementation (static: libstb0
// may carry its own copy).
#define STB_TRUETYPE_IMPLEMENTATION
#define STBTT_STATIC
#include <stb_easy_font.h>
#include <stb_truetype.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <mutex>

namespace fleetbed::renders::detail {
namespace {

constexpr int kFirstChar = 32, kCharCount = 95;  // printable ASCII
// Capital height of DejaVu Sans as a share of its em (its 'H' is 1493 of 2048 units):
// the em size that makes capitals kCapHeight px high at scale 1.
constexpr float kDejaVuCapShare = 0.729f;

struct LoadedFont {
  TextFont info;
  std::vector<unsigned char> data;  // the whole .ttf file
  stbtt_fontinfo font{};
  float em_px = kCapHeight / kDejaVuCapShare;  // em size at scale 1
};

bool read_bytes(const std::string& path, std::vector<unsigned char>& data) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  data.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return !data.empty();
}

LoadedFont load_font() {
  LoadedFont loaded;
  std::vector<std::string> candidates;
  const char* env = std::getenv("FLEETBED_FONT");
  const bool from_env = env != nullptr && *env != '\0';
  if (from_env) {
    candidates.push_back(env);
  } else {
    candidates = {"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
                  "/usr/share/fonts/TTF/DejaVuSans.ttf", "/usr/share/fonts/dejavu/DejaVuSans.ttf"};
  }
  for (const std::string& path : candidates) {
    if (!read_bytes(path, loaded.data)) continue;
    const int offset = stbtt_GetFontOffsetForIndex(loaded.data.data(), 0);
    if (offset < 0 || !stbtt_InitFont(&loaded.font, loaded.data.data(), offset)) {
      loaded.info.note = path + " is not a TrueType font";
      loaded.data.clear();
      return loaded;
    }
    // Capitals kCapHeight px high whatever the font: measure its 'H'.
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    const float units_per_em = 1.0f / stbtt_ScaleForMappingEmToPixels(&loaded.font, 1.0f);
    if (stbtt_GetCodepointBox(&loaded.font, 'H', &x0, &y0, &x1, &y1) && y1 > 0)
      loaded.em_px = kCapHeight * units_per_em / static_cast<float>(y1);
    loaded.info.truetype = true;
    loaded.info.path = path;
    return loaded;
  }
  loaded.info.note = from_env ? std::string("FLEETBED_FONT=") + env + " cannot be read"
                              : "no DejaVuSans.ttf (install fonts-dejavu-core, or set "
                                "FLEETBED_FONT to a .ttf file)";
  return loaded;
}

const LoadedFont& loaded_font() {
  static const LoadedFont font = load_font();
  return font;
}

// Packs the printable ASCII glyphs at `em_px`, oversampled 2 x 2 for sub-pixel placement.
std::unique_ptr<GlyphAtlas> pack_atlas(const LoadedFont& font, float em_px) {
  auto atlas = std::make_unique<GlyphAtlas>();
  atlas->chars.resize(sizeof(stbtt_packedchar) * kCharCount);
  auto* chars = reinterpret_cast<stbtt_packedchar*>(atlas->chars.data());
  for (int side = 256; side <= 4096; side *= 2) {
    atlas->width = atlas->height = side;
    atlas->alpha.assign(static_cast<size_t>(side) * static_cast<size_t>(side), 0);
    stbtt_pack_context pack;
    if (!stbtt_PackBegin(&pack, atlas->alpha.data(), side, side, 0, 1, nullptr)) break;
    stbtt_PackSetOversampling(&pack, 2, 2);
    const int ok = stbtt_PackFontRange(&pack, font.data.data(), 0, STBTT_POINT_SIZE(em_px),
                                       kFirstChar, kCharCount, chars);
    stbtt_PackEnd(&pack);
    if (ok) return atlas;
  }
  return nullptr;
}

const GlyphAtlas* atlas_for(float scale) {
  static std::mutex mutex;
  static std::map<int, std::unique_ptr<GlyphAtlas>> atlases;  // key: scale in 1/100
  const int key = static_cast<int>(std::lround(scale * 100.0f));
  std::lock_guard<std::mutex> lock(mutex);
  auto& slot = atlases[key];
  if (!slot) slot = pack_atlas(loaded_font(), loaded_font().em_px * key / 100.0f);
  return slot.get();
}

int glyph_index(char c) {
  const int code = static_cast<unsigned char>(c);
  return code >= kFirstChar && code < kFirstChar + kCharCount ? code - kFirstChar : '?' - 32;
}

}  // namespace

const TextFont& text_font() { return loaded_font().info; }

TextQuads layout_truetype(const std::string& text, float x, float y, float scale) {
  TextQuads out;
  out.atlas = atlas_for(scale);
  if (!out.atlas) return out;
  const auto* chars = reinterpret_cast<const stbtt_packedchar*>(out.atlas->chars.data());
  float pen_x = x, baseline = y + kCapHeight * scale;
  for (char c : text) {
    if (c == '\n') {
      pen_x = x;
      baseline += kLineHeight * scale;
      continue;
    }
    stbtt_aligned_quad q;
    stbtt_GetPackedQuad(chars, out.atlas->width, out.atlas->height, glyph_index(c), &pen_x,
                        &baseline, &q, 0);
    if (q.x1 <= q.x0) continue;  // a space
    out.quads.insert(out.quads.end(), {q.x0, q.y0, q.x1, q.y1, q.s0, q.t0, q.s1, q.t1});
  }
  return out;
}

}  // namespace fleetbed::renders::detail

namespace fleetbed::renders {

Point2 text_size_px(const std::string& text, float scale) {
  if (!detail::text_font().truetype) {
    std::vector<char> buffer(text.begin(), text.end());
    buffer.push_back('\0');
    return {scale * static_cast<float>(stb_easy_font_width(buffer.data())),
            scale * static_cast<float>(stb_easy_font_height(buffer.data()))};
  }
  const detail::GlyphAtlas* atlas = detail::atlas_for(scale);
  if (!atlas) return {0.0f, 0.0f};
  const auto* chars = reinterpret_cast<const stbtt_packedchar*>(atlas->chars.data());
  float width = 0.0f, line = 0.0f;
  int lines = text.empty() ? 0 : 1;
  for (char c : text) {
    if (c == '\n') {
      width = std::max(width, line);
      line = 0.0f;
      ++lines;
      continue;
    }
    line += chars[detail::glyph_index(c)].xadvance;
  }
  return {std::ceil(std::max(width, line)), detail::kLineHeight * scale * lines};
}

std::string text_font_description() {
  const detail::TextFont& font = detail::text_font();
  return font.truetype ? "TrueType " + font.path : "bitmap font (stb_easy_font): " + font.note;
}

}  // namespace fleetbed::renders
