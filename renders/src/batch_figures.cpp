// summary.png of a batch: rate bars with Wilson whiskers per group, and a histogram of
// planning time.
#include "fleetbed/renders/batch_figures.h"

#include "fleetbed/renders/colors.h"
#include "fleetbed/renders/gl_painter.h"
#include "fleetbed/renders/image_io.h"
#include "shape_util.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace fleetbed::renders {
namespace {

using detail::make_shape;
using detail::make_text;
using detail::pt;
using detail::rect_points;

float figure_ui(int height) {
  return std::max(1.0f, std::round(static_cast<float>(height) / 360.0f));
}

std::string format(const char* fmt, double value) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, value);
  return buf;
}

// The horizontal extent shared by both charts, px.
struct Columns {
  double left = 0.0;
  double right = 0.0;
};
Columns chart_columns(int width, float ui) { return {70.0 * ui, width - 20.0 * ui}; }

// Horizontal grid lines with labels at `ticks` (values), mapped by `y_of`.
template <class YOf>
void add_y_axis(const std::vector<double>& ticks, const char* fmt, const Columns& c, YOf y_of,
                float ui, Picture& picture) {
  for (double v : ticks) {
    const double y = y_of(v);
    picture.overlay.push_back(
        make_shape(ShapeType::lines, palette::grid, {pt(c.left, y), pt(c.right, y)}, ui));
    const std::string label = format(fmt, v);
    const Point2 size = text_size_px(label, ui);
    picture.overlay.push_back(
        make_text(label, c.left - 7 * ui - size.x, y - 3.5 * ui, ui, palette::text));
  }
}

void add_centred_text(const std::string& text, double cx, double y, float scale, Picture& picture) {
  picture.overlay.push_back(
      make_text(text, cx - 0.5 * text_size_px(text, scale).x, y, scale, palette::text));
}

void add_rate_chart(const BatchFigureData& data, int width, int height, float ui,
                    Picture& picture) {
  const RateChartLayout layout = rate_chart_layout(data, width, height);
  const Columns c = chart_columns(width, ui);
  auto y_of = [&](double rate) { return layout.zero_y + rate * (layout.one_y - layout.zero_y); };
  add_y_axis({0.0, 0.2, 0.4, 0.6, 0.8, 1.0}, "%.1f", c, y_of, ui, picture);
  picture.overlay.push_back(make_text("rate", 8 * ui, layout.one_y - 16 * ui, ui, palette::text));
  // Bars first, whiskers and numbers over them.
  for (const BarPlace& bar : layout.bars) {
    const RateGroup& g = data.groups[bar.group];
    const RateBar& r = bar.collision ? g.collision : g.success;
    const Color color = bar.collision ? batch_palette::collision : batch_palette::success;
    if (r.runs > 0 && r.rate > 0.0)
      picture.overlay.push_back(make_shape(
          ShapeType::fill, color, rect_points(bar.x0, y_of(r.rate), bar.x1, layout.zero_y)));
  }
  for (const BarPlace& bar : layout.bars) {
    const RateGroup& g = data.groups[bar.group];
    const RateBar& r = bar.collision ? g.collision : g.success;
    const double cx = 0.5 * (bar.x0 + bar.x1), cap = 0.25 * (bar.x1 - bar.x0);
    if (r.runs == 0) {
      add_centred_text("no runs", cx, layout.zero_y - 14 * ui, ui, picture);
      continue;
    }
    const double lo = y_of(r.lower), hi = y_of(r.upper);
    picture.overlay.push_back(make_shape(ShapeType::lines, palette::text,
                                         {pt(cx, lo), pt(cx, hi), pt(cx - cap, lo),
                                          pt(cx + cap, lo), pt(cx - cap, hi), pt(cx + cap, hi)},
                                         1.5f * ui));
    add_centred_text(format("%.3f", r.rate), cx, hi - 13 * ui, ui, picture);
  }
  // Group labels under the axis.
  for (std::size_t i = 0; i < data.groups.size(); ++i) {
    double x0 = 1e300, x1 = -1e300;
    for (const BarPlace& bar : layout.bars)
      if (bar.group == i) x0 = std::min(x0, bar.x0), x1 = std::max(x1, bar.x1);
    const RateGroup& g = data.groups[i];
    add_centred_text(g.label, 0.5 * (x0 + x1), layout.zero_y + 6 * ui, ui, picture);
    add_centred_text("n = " + std::to_string(std::max(g.success.runs, g.collision.runs)),
                     0.5 * (x0 + x1), layout.zero_y + 18 * ui, ui, picture);
  }
  picture.overlay.push_back(make_shape(ShapeType::lines, palette::axis,
                                       {pt(c.left, layout.zero_y), pt(c.right, layout.zero_y)},
                                       ui));
  // Legend at the top right.
  double lx = c.right - 230 * ui;
  const double ly = layout.one_y - 18 * ui;
  for (const auto& [color, label] : {std::pair{batch_palette::success, "success"},
                                     std::pair{batch_palette::collision, "collision"}}) {
    picture.overlay.push_back(
        make_shape(ShapeType::fill, color, rect_points(lx, ly, lx + 14 * ui, ly + 8 * ui)));
    picture.overlay.push_back(make_text(label, lx + 18 * ui, ly, ui, palette::text));
    lx += 80 * ui;
  }
  picture.overlay.push_back(make_text("| 95 % Wilson", lx, ly, ui, palette::text));
}

// Round tick spacing (1, 2, 5 x 10^k) giving about `count` ticks over [0, span].
double tick_step(double span, int count) {
  const double raw = std::max(span, 1e-12) / count;
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * decade >= raw) return m * decade;
  return 10.0 * decade;
}

void add_histogram(const BatchFigureData& data, int width, int height, float ui, Picture& picture) {
  const Columns c = chart_columns(width, ui);
  const double top = 0.62 * height, bottom = height - 45.0 * ui;
  const int bins = std::clamp(
      static_cast<int>(std::ceil(std::log2(std::max<std::size_t>(data.planning_s.size(), 1)))) + 1,
      1, 40);
  const Histogram h = planning_time_histogram(data.planning_s, bins);
  const long most = h.counts.empty() ? 0 : *std::max_element(h.counts.begin(), h.counts.end());
  const double y_max = std::max(1.0, most * 1.1);
  auto y_of = [&](double n) { return bottom - n / y_max * (bottom - top); };
  std::vector<double> ticks;
  const double ystep = std::max(1.0, std::round(tick_step(y_max, 4)));
  for (double n = 0.0; n <= y_max; n += ystep) ticks.push_back(n);
  add_y_axis(ticks, "%.0f", c, y_of, ui, picture);
  const double span = h.bin_width * static_cast<double>(h.counts.size());
  auto x_of = [&](double s) { return c.left + s / span * (c.right - c.left); };
  for (std::size_t i = 0; i < h.counts.size(); ++i) {
    if (h.counts[i] == 0) continue;
    picture.overlay.push_back(make_shape(
        ShapeType::fill, batch_palette::histogram,
        rect_points(x_of(h.bin_width * i) + 0.5 * ui, y_of(static_cast<double>(h.counts[i])),
                    x_of(h.bin_width * (i + 1)) - 0.5 * ui, bottom)));
  }
  const double xstep = tick_step(span, 8);
  for (double s = 0.0; s <= span + 1e-9 * xstep; s += xstep) {
    picture.overlay.push_back(make_shape(ShapeType::lines, palette::axis,
                                         {pt(x_of(s), bottom), pt(x_of(s), bottom + 4 * ui)}, ui));
    add_centred_text(format("%g", s), x_of(s), bottom + 7 * ui, ui, picture);
  }
  picture.overlay.push_back(make_shape(ShapeType::line_loop, palette::axis,
                                       rect_points(c.left, top, c.right, bottom), ui));
  add_centred_text("planning time (s), " + std::to_string(data.planning_s.size()) + " runs",
                   0.5 * (c.left + c.right), height - 18 * ui, ui, picture);
  picture.overlay.push_back(make_text("runs", 8 * ui, top - 16 * ui, ui, palette::text));
}

}  // namespace

RateChartLayout rate_chart_layout(const BatchFigureData& data, int width, int height) {
  const float ui = figure_ui(height);
  const Columns c = chart_columns(width, ui);
  RateChartLayout layout;
  layout.one_y = 60.0 * ui;
  layout.zero_y = 0.5 * height - 10.0 * ui;
  const std::size_t groups = std::max<std::size_t>(data.groups.size(), 1);
  const double slot = (c.right - c.left) / static_cast<double>(groups);
  const double bar = std::min(0.3 * slot, 70.0 * ui), gap = std::min(0.1 * slot, 8.0 * ui);
  for (std::size_t i = 0; i < data.groups.size(); ++i) {
    const double cx = c.left + slot * (static_cast<double>(i) + 0.5);
    layout.bars.push_back({i, false, std::round(cx - 0.5 * gap - bar), std::round(cx - 0.5 * gap)});
    layout.bars.push_back({i, true, std::round(cx + 0.5 * gap), std::round(cx + 0.5 * gap + bar)});
  }
  return layout;
}

Histogram planning_time_histogram(const std::vector<double>& values, int bins) {
  Histogram h;
  bins = std::max(bins, 1);
  double largest = 0.0;
  for (double v : values)
    if (std::isfinite(v)) largest = std::max(largest, v);
  h.bin_width = largest > 0.0 ? largest / bins : 1.0;
  h.counts.assign(static_cast<std::size_t>(bins), 0);
  for (double v : values) {
    if (!std::isfinite(v)) continue;
    const auto bin = static_cast<long>(std::floor(std::max(v, 0.0) / h.bin_width));
    ++h.counts[static_cast<std::size_t>(std::clamp<long>(bin, 0, bins - 1))];
  }
  return h;
}

Picture build_batch_summary_picture(const BatchFigureData& data, int width, int height) {
  Picture picture;
  picture.width = width;
  picture.height = height;
  picture.background = palette::background;
  const float ui = figure_ui(height);
  add_centred_text(data.title, 0.5 * width, 6 * ui, ui + 1.0f, picture);
  add_rate_chart(data, width, height, ui, picture);
  add_histogram(data, width, height, ui, picture);
  return picture;
}

std::string write_batch_summary_png(const BatchFigureData& data, const std::string& path, int width,
                                    int height, GlBackend gl, std::string& context) {
  std::string error;
  std::unique_ptr<GlContext> gl_context = create_offscreen_context(gl, width, height, error);
  if (!gl_context) return "cannot render " + path + ": " + error;
  context = gl_context->description();
  std::vector<std::uint8_t> rgb;
  if (!paint_picture(*gl_context, build_batch_summary_picture(data, width, height), error) ||
      !gl_context->read_rgb(rgb, error))
    return path + ": " + error;
  try {
    write_png(path, width, height, rgb);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

}  // namespace fleetbed::renders
