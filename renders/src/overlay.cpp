// Pixel-space parts of the scene pictures (y down from the top-left corner).
#include "overlay.h"

#include "fleetbed/renders/colors.h"
#include "shape_util.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

namespace fleetbed::renders::detail {
namespace {

constexpr size_t kMaxLegendVehicles = 16;

std::string format(const char* fmt, double value) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, value);
  return buf;
}

void add_panel(double x0, double y0, double x1, double y1, float ui, Picture& picture) {
  const auto r = rect_points(x0, y0, x1, y1);
  picture.overlay.push_back(make_shape(ShapeType::fill, palette::panel, r));
  picture.overlay.push_back(
      make_shape(ShapeType::line_loop, palette::panel_edge, r, std::max(1.0f, 0.5f * ui)));
}

// The largest of 1, 2, 5 x 10^k not above `metres`.
double round_length(double metres) {
  if (!(metres > 0.0) || !std::isfinite(metres)) return 1.0;
  const double decade = std::pow(10.0, std::floor(std::log10(metres)));
  for (double m : {5.0, 2.0, 1.0})
    if (m * decade <= metres) return m * decade;
  return decade;
}

std::string length_label(double metres) {
  if (metres >= 1000.0) return format("%g km", metres / 1000.0);
  if (metres < 1.0) return format("%g cm", metres * 100.0);
  return format("%g m", metres);
}

std::string time_label(double t) { return format("t = %.2f s", t); }

size_t collisions_until(const SceneData& scene, double t) {
  size_t n = 0;
  for (const CollisionEvent& e : scene.collisions) n += e.t <= t ? 1 : 0;
  return n;
}

enum class Symbol { plan, waypoint, trail, now, start_goal, violation, collision };

std::vector<std::pair<Symbol, std::string>> legend_symbols(bool figure) {
  std::vector<std::pair<Symbol, std::string>> symbols = {
      {Symbol::plan, "planned path"},
      {Symbol::waypoint, "waypoints (colour: time)"},
      {Symbol::trail, "executed path"}};
  if (!figure) symbols.push_back({Symbol::now, "planned position now"});
  symbols.push_back({Symbol::start_goal, figure ? "start / goal" : "goal"});
  symbols.push_back({Symbol::violation, "curvature > 1/R_min"});
  symbols.push_back({Symbol::collision, "collision"});
  return symbols;
}

std::vector<std::string> legend_names(const SceneData& scene) {
  std::vector<std::string> names;
  for (size_t i = 0; i < scene.vehicles.size() && i < kMaxLegendVehicles; ++i)
    names.push_back(scene.vehicles[i].spec->name);
  if (scene.vehicles.size() > kMaxLegendVehicles)
    names.push_back("+" + std::to_string(scene.vehicles.size() - kMaxLegendVehicles) + " more");
  return names;
}

// Layout constants of the column, in px at ui = 1.
constexpr double kPad = 6.0, kRow = 11.0, kIcon = 22.0;

// The little picture in front of a legend label, centred vertically on cy.
void add_symbol(Symbol symbol, double ix, double cy, float ui, Picture& picture) {
  const Color sample = vehicle_color(0);
  const double cx = ix + 0.5 * kIcon * ui, icon = kIcon * ui;
  switch (symbol) {
    case Symbol::plan:
      picture.overlay.push_back(make_shape(ShapeType::lines, lighten(sample, 0.3),
                                           {pt(ix, cy), pt(ix + icon, cy)}, 1.5f * ui));
      break;
    case Symbol::waypoint:
      for (int k = 0; k < 3; ++k)
        picture.overlay.push_back(
            make_shape(ShapeType::fill, time_color(0.1 + 0.4 * k),
                       circle_points(Vec2(ix + (3 + 8 * k) * ui, cy), 2.5 * ui, 12)));
      break;
    case Symbol::trail:
      picture.overlay.push_back(make_shape(ShapeType::lines, darken(sample, 0.15),
                                           {pt(ix, cy), pt(ix + icon, cy)}, 2.5f * ui));
      break;
    case Symbol::now:
      picture.overlay.push_back(make_shape(ShapeType::line_loop, darken(sample, 0.3),
                                           circle_points(Vec2(cx, cy), 4.5 * ui, 16), 2.0f * ui));
      break;
    case Symbol::start_goal:
      picture.overlay.push_back(make_shape(
          ShapeType::line_loop, darken(sample, 0.2),
          rect_points(ix + 2 * ui, cy - 3 * ui, ix + icon - 2 * ui, cy + 3 * ui), 1.5f * ui));
      break;
    case Symbol::violation:
      picture.overlay.push_back(make_shape(ShapeType::line_loop, palette::violation,
                                           circle_points(Vec2(cx, cy), 5.0 * ui, 16), 1.5f * ui));
      break;
    case Symbol::collision:
      picture.overlay.push_back(
          make_shape(ShapeType::lines, palette::collision,
                     {pt(cx - 4 * ui, cy - 4 * ui), pt(cx + 4 * ui, cy + 4 * ui),
                      pt(cx - 4 * ui, cy + 4 * ui), pt(cx + 4 * ui, cy - 4 * ui)},
                     2.5f * ui));
      break;
  }
}

// A scale bar of a round length, `x0` at its left end and `y` at its baseline.
void add_scale_bar_at(const View& view, double x0, double y, double max_px, float ui,
                      Picture& picture) {
  const double metres = round_length(view.metres(max_px));
  const double len = metres * view.pixels_per_metre;
  const std::string label = length_label(metres);
  const Point2 size = text_size_px(label, ui);
  picture.overlay.push_back(
      make_shape(ShapeType::fill, palette::text, rect_points(x0, y - 2.0 * ui, x0 + len, y)));
  for (double x : {x0, x0 + len - ui})
    picture.overlay.push_back(
        make_shape(ShapeType::fill, palette::text, rect_points(x, y - 6.0 * ui, x + ui, y)));
  picture.overlay.push_back(
      make_text(label, x0 + 0.5 * (len - size.x), y - size.y - 6.0 * ui, ui, palette::text));
}

// The time colour bar over [0, plan duration] at the top-left (x0, y) with a cursor at t.
double add_time_bar(const SceneData& scene, double x0, double x1, double y, double t, float ui,
                    Picture& picture) {
  const double bar_h = 8.0 * ui;
  const int steps = 48;
  for (int i = 0; i < steps; ++i) {
    const double a = x0 + (x1 - x0) * i / steps, b = x0 + (x1 - x0) * (i + 1) / steps;
    picture.overlay.push_back(make_shape(ShapeType::fill, time_color((i + 0.5) / steps),
                                         rect_points(a, y, b, y + bar_h)));
  }
  const double duration = scene.plan_duration;
  if (t >= 0.0 && duration > 0.0) {
    const double cx = x0 + (x1 - x0) * std::clamp(t / duration, 0.0, 1.0);
    picture.overlay.push_back(
        make_shape(ShapeType::fill, palette::text,
                   rect_points(cx - ui, y - 2 * ui, cx + ui, y + bar_h + 2 * ui)));
  }
  const std::string lo = "0 s", hi = format("%.1f s", duration), mid = "plan time";
  const double ty = y + bar_h + 3 * ui;
  picture.overlay.push_back(make_text(lo, x0, ty, ui, palette::text));
  picture.overlay.push_back(make_text(hi, x1 - text_size_px(hi, ui).x, ty, ui, palette::text));
  picture.overlay.push_back(
      make_text(mid, 0.5 * (x0 + x1 - text_size_px(mid, ui).x), ty, ui, palette::text));
  return ty + kRow * ui;
}

void add_compact_overlay(const SceneData& scene, const View& view, bool figure, double t, float ui,
                         Picture& picture) {
  const double pad = kPad * ui;
  if (!figure) {
    const std::string stamp = time_label(t);
    const size_t collisions = collisions_until(scene, t);
    const std::string count = "collisions: " + std::to_string(collisions);
    const Point2 a = text_size_px(stamp, ui), b = text_size_px(count, ui);
    add_panel(0.5 * pad, 0.5 * pad, 1.5 * pad + std::max(a.x, b.x), 1.5 * pad + a.y + b.y, ui,
              picture);
    picture.overlay.push_back(make_text(stamp, pad, pad, ui, palette::text));
    picture.overlay.push_back(
        make_text(count, pad, pad + a.y, ui, collisions > 0 ? palette::collision : palette::text));
  }
  const double y = view.height - pad;
  add_panel(0.5 * pad, y - 16 * ui, 60 * ui + pad, y + 0.5 * pad, ui, picture);
  add_scale_bar_at(view, pad, y, 50.0 * ui, ui, picture);
}

}  // namespace

double legend_column_width(const SceneData& scene, bool figure, float ui) {
  double text_w = 0.0;
  for (const auto& n : legend_names(scene))
    text_w = std::max<double>(text_w, text_size_px(n, ui).x);
  for (const auto& s : legend_symbols(figure))
    text_w = std::max<double>(text_w, text_size_px(s.second, ui).x);
  double width = (kIcon + kPad) * ui + text_w;
  width = std::max<double>(width, text_size_px(scene.scenario->name + ": plan", ui).x);
  width = std::max<double>(width, text_size_px(time_label(999.99), ui + 1.0f).x);
  return width + 4.0 * kPad * ui;
}

void add_vehicle_labels(const SceneData& scene, const View& view, double t, float ui,
                        Picture& picture) {
  for (size_t i = 0; i < scene.vehicles.size(); ++i) {
    const VehicleScene& v = scene.vehicles[i];
    const VehicleState s = vehicle_state_at(scene, i, t);
    const Vec2 p = view.to_pixel(s.pose.position());
    const double r = v.spec->model.bounding_radius() * view.pixels_per_metre;
    const Point2 size = text_size_px(v.spec->name, ui);
    const double x = p.x() + 0.7 * r + 2.0 * ui, y = p.y() - 0.7 * r - size.y - 2.0 * ui;
    picture.overlay.push_back(
        make_shape(ShapeType::fill, with_alpha(palette::background, 170),
                   rect_points(x - ui, y - ui, x + size.x + ui, y + 10.0 * ui)));  // descenders
    picture.overlay.push_back(make_text(v.spec->name, x, y, ui, darken(v.color, 0.45)));
  }
}

void add_overlay(const SceneData& scene, const View& view, const std::string& title, bool figure,
                 double t, float ui, Picture& picture) {
  if (view.reserved_right <= 0.0) {
    add_compact_overlay(scene, view, figure, t, ui, picture);
    return;
  }
  const double pad = kPad * ui, row = kRow * ui, icon = kIcon * ui;
  const double x0 = view.width - view.reserved_right + pad, x1 = view.width - pad;
  add_panel(x0, pad, x1, view.height - pad, ui, picture);
  const double ix = x0 + pad, tx = ix + icon + pad, right = x1 - pad;
  double y = 2.0 * pad;

  picture.overlay.push_back(make_text(title, ix, y, ui, palette::text));
  y += 1.5 * row;
  if (!figure) {
    const float big = ui + 1.0f;
    picture.overlay.push_back(make_text(time_label(t), ix, y, big, palette::text));
    y += row * big / ui;
    picture.overlay.push_back(
        make_text(format("of %.2f s", scene.end_time), ix, y, ui, palette::text));
    y += row;
    const size_t collisions = collisions_until(scene, t);
    picture.overlay.push_back(make_text("collisions: " + std::to_string(collisions), ix, y, ui,
                                        collisions > 0 ? palette::collision : palette::text));
    y += 1.5 * row;
  }
  const auto names = legend_names(scene);
  for (size_t i = 0; i < names.size(); ++i) {
    if (i < scene.vehicles.size() && i < kMaxLegendVehicles)
      picture.overlay.push_back(make_shape(ShapeType::fill, scene.vehicles[i].color,
                                           rect_points(ix, y, ix + icon, y + 7.0 * ui)));
    picture.overlay.push_back(make_text(names[i], tx, y, ui, palette::text));
    y += row;
  }
  y += 0.5 * row;
  for (const auto& [symbol, label] : legend_symbols(figure)) {
    add_symbol(symbol, ix, y + 3.5 * ui, ui, picture);
    picture.overlay.push_back(make_text(label, tx, y, ui, palette::text));
    y += row;
  }
  y += 0.5 * row;
  add_time_bar(scene, ix, right, y, figure ? -1.0 : t, ui, picture);
  add_scale_bar_at(view, ix, view.height - 3.0 * pad, right - ix, ui, picture);
}

}  // namespace fleetbed::renders::detail
