#include "fleetbed/renders/plots.h"

#include "fleetbed/renders/colors.h"
#include "shape_util.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace fleetbed::renders {
namespace {

using detail::make_shape;
using detail::make_text;
using detail::pt;

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void include(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool empty() const { return !(hi >= lo); }
};

std::string tick_label(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", std::abs(v) < 1e-12 ? 0.0 : v);
  return buf;
}

// Round tick spacing (1, 2, 5 x 10^k) giving about `count` ticks over the range.
double tick_step(double span, int count) {
  const double raw = span / std::max(count, 1);
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * decade >= raw) return m * decade;
  return 10.0 * decade;
}

}  // namespace

Picture build_plot_picture(const PlotSpec& plot, int width, int height) {
  Picture picture;
  picture.width = width;
  picture.height = height;
  picture.background = palette::background;
  const float ui = std::max(1.0f, std::round(static_cast<float>(height) / 360.0f));

  // Data ranges; the log axis works in log10(y) and spans whole decades.
  Range xr, yr;
  for (const PlotSeries& s : plot.series)
    for (const Vec2& p : s.points) {
      if (plot.log_y && !(p.y() > 0.0)) continue;
      xr.include(p.x());
      yr.include(plot.log_y ? std::log10(p.y()) : p.y());
    }
  if (xr.empty()) xr = {0.0, 1.0};
  if (yr.empty()) yr = {0.0, 1.0};
  if (plot.log_y) {
    // Whole decades, with data (and a threshold line) never on the frame itself.
    yr.lo = std::floor(yr.lo - 0.05);
    yr.hi = std::max(std::ceil(yr.hi + 0.05), yr.lo + 1.0);
  } else {
    yr.lo = std::min(yr.lo, 0.0);
    const double pad = 0.08 * std::max(yr.hi - yr.lo, 1e-9);
    yr.hi += pad;
  }
  if (xr.hi - xr.lo < 1e-12) xr.hi = xr.lo + 1.0;

  // Plot area in pixels.
  const double left = 70.0 * ui, right = width - 20.0 * ui, top = 44.0 * ui,
               bottom = height - 45.0 * ui;
  auto px = [&](double x) { return left + (x - xr.lo) / (xr.hi - xr.lo) * (right - left); };
  auto py = [&](double y) { return bottom - (y - yr.lo) / (yr.hi - yr.lo) * (bottom - top); };

  // Grid, ticks and tick labels.
  const double xstep = tick_step(xr.hi - xr.lo, 8);
  for (double x = std::ceil(xr.lo / xstep) * xstep; x <= xr.hi + 1e-9 * xstep; x += xstep) {
    picture.overlay.push_back(
        make_shape(ShapeType::lines, palette::grid, {pt(px(x), top), pt(px(x), bottom)}, ui));
    picture.overlay.push_back(make_shape(ShapeType::lines, palette::axis,
                                         {pt(px(x), bottom), pt(px(x), bottom + 4 * ui)}, ui));
    const std::string label = tick_label(x);
    picture.overlay.push_back(make_text(label, px(x) - 0.5 * text_size_px(label, ui).x,
                                        bottom + 7 * ui, ui, palette::text));
  }
  const double ystep = plot.log_y ? 1.0 : tick_step(yr.hi - yr.lo, 6);
  for (double y = std::ceil(yr.lo / ystep) * ystep; y <= yr.hi + 1e-9 * ystep; y += ystep) {
    picture.overlay.push_back(
        make_shape(ShapeType::lines, palette::grid, {pt(left, py(y)), pt(right, py(y))}, ui));
    picture.overlay.push_back(make_shape(ShapeType::lines, palette::axis,
                                         {pt(left - 4 * ui, py(y)), pt(left, py(y))}, ui));
    const std::string label = plot.log_y ? tick_label(std::pow(10.0, y)) : tick_label(y);
    const Point2 size = text_size_px(label, ui);
    picture.overlay.push_back(
        make_text(label, left - 7 * ui - size.x, py(y) - 3.5 * ui, ui, palette::text));
  }
  if (plot.log_y)  // minor ticks at 2..9 x 10^k
    for (double d = yr.lo; d < yr.hi; d += 1.0)
      for (int m = 2; m <= 9; ++m) {
        const double y = py(d + std::log10(m));
        picture.overlay.push_back(
            make_shape(ShapeType::lines, palette::axis, {pt(left - 2 * ui, y), pt(left, y)}, ui));
      }

  // Series, clipped to the plot area by construction of the ranges.
  for (const PlotSeries& s : plot.series) {
    std::vector<Vec2> line;
    for (const Vec2& p : s.points) {
      if (plot.log_y && !(p.y() > 0.0)) continue;
      line.emplace_back(px(p.x()), py(plot.log_y ? std::log10(p.y()) : p.y()));
    }
    if (line.size() < 2) continue;
    if (s.dashed)
      picture.overlay.push_back(make_shape(ShapeType::lines, s.color,
                                           detail::dashed(line, 8.0 * ui, 5.0 * ui), 1.5f * ui));
    else
      picture.overlay.push_back(
          make_shape(ShapeType::line_strip, s.color, detail::to_points(line), 2.0f * ui));
  }

  // Frame, title, axis labels, legend.
  picture.overlay.push_back(make_shape(ShapeType::line_loop, palette::axis,
                                       detail::rect_points(left, top, right, bottom), ui));
  const Point2 title = text_size_px(plot.title, ui + 1.0f);
  picture.overlay.push_back(
      make_text(plot.title, 0.5 * (left + right - title.x), 6 * ui, ui + 1.0f, palette::text));
  const Point2 xl = text_size_px(plot.x_label, ui);
  picture.overlay.push_back(
      make_text(plot.x_label, 0.5 * (left + right - xl.x), height - 18 * ui, ui, palette::text));
  picture.overlay.push_back(make_text(plot.y_label, 8 * ui, 30 * ui, ui, palette::text));
  double ly = top + 8 * ui;
  for (const PlotSeries& s : plot.series) {
    if (s.label.empty()) continue;
    const Point2 size = text_size_px(s.label, ui);
    const double lx = right - 10 * ui - size.x;
    picture.overlay.push_back(
        make_shape(ShapeType::fill, with_alpha(palette::background, 220),
                   detail::rect_points(lx - 30 * ui, ly - 2 * ui, right - 4 * ui, ly + 9 * ui)));
    const std::vector<Vec2> sample = {Vec2(lx - 26 * ui, ly + 3.5 * ui),
                                      Vec2(lx - 6 * ui, ly + 3.5 * ui)};
    picture.overlay.push_back(make_shape(
        ShapeType::lines, s.color,
        s.dashed ? detail::dashed(sample, 6.0 * ui, 3.0 * ui) : detail::to_points(sample),
        2.0f * ui));
    picture.overlay.push_back(make_text(s.label, lx, ly, ui, palette::text));
    ly += 11 * ui;
  }
  return picture;
}

PlotSpec convergence_plot(const std::vector<IterationRecord>& history, double grad_tolerance) {
  PlotSpec plot;
  plot.title = "CHOMP convergence";
  plot.x_label = "iteration";
  plot.y_label = "||grad U||";
  plot.log_y = true;
  PlotSeries grad{"||grad U||", vehicle_color(0), {}, false};
  for (const IterationRecord& r : history) grad.points.emplace_back(r.iteration, r.grad_norm);
  plot.series.push_back(grad);
  if (grad_tolerance > 0.0 && std::isfinite(grad_tolerance)) {
    const double x0 = history.empty() ? 0.0 : history.front().iteration;
    const double x1 = history.empty() ? 1.0 : std::max<double>(history.back().iteration, x0 + 1.0);
    char label[64];
    std::snprintf(label, sizeof label, "threshold %g", grad_tolerance);
    plot.series.push_back(
        {label, palette::threshold, {Vec2(x0, grad_tolerance), Vec2(x1, grad_tolerance)}, true});
  }
  return plot;
}

PlotSpec curvature_plot(const SceneData& scene) {
  PlotSpec plot;
  plot.title = "Plan curvature";
  plot.x_label = "arc length (m)";
  plot.y_label = "|curvature| (1/m)";
  // One dashed kappa_max line per distinct limit: in the vehicle's colour when only one
  // vehicle has it, dark grey when several share it.
  struct Limit {
    double kappa = 0.0;
    double length = 0.0;
    std::vector<size_t> vehicles;
  };
  std::vector<Limit> limits;
  for (size_t i = 0; i < scene.vehicles.size(); ++i) {
    const VehicleScene& v = scene.vehicles[i];
    if (!v.plan) continue;
    const auto s = cumulative_arc_length(*v.plan);
    const auto k = waypoint_curvatures(*v.plan);
    PlotSeries series{v.spec->name, v.color, {}, false};
    for (size_t j = 0; j < s.size(); ++j) series.points.emplace_back(s[j], std::abs(k[j]));
    plot.series.push_back(series);
    const double kappa_max = v.spec->model.max_curvature();
    if (!std::isfinite(kappa_max) || s.empty()) continue;
    auto same = std::find_if(limits.begin(), limits.end(), [&](const Limit& l) {
      return std::abs(l.kappa - kappa_max) <= 1e-9 * kappa_max;
    });
    if (same == limits.end()) same = limits.insert(limits.end(), Limit{kappa_max, 0.0, {}});
    same->length = std::max(same->length, std::max(s.back(), 1e-3));
    same->vehicles.push_back(i);
  }
  for (const Limit& l : limits) {
    char label[64];
    std::snprintf(label, sizeof label, "kappa_max %.3g 1/m", l.kappa);
    const Color c =
        l.vehicles.size() == 1 ? darken(scene.vehicles[l.vehicles[0]].color, 0.2) : palette::axis;
    std::string name = label;
    if (l.vehicles.size() == 1) name += " (" + scene.vehicles[l.vehicles[0]].spec->name + ")";
    plot.series.push_back({name, c, {Vec2(0.0, l.kappa), Vec2(l.length, l.kappa)}, true});
  }
  return plot;
}

}  // namespace fleetbed::renders
