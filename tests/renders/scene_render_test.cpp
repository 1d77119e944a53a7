// Renders a known scene off-screen and checks pixels of the PNG read back from disk.
#include "fleetbed/renders/colors.h"
#include "fleetbed/renders/gl_context.h"
#include "fleetbed/renders/gl_painter.h"
#include "fleetbed/renders/image_io.h"
#include "fleetbed/renders/scene_data.h"
#include "fleetbed/renders/scene_pictures.h"
#include "fleetbed/renders/view.h"
#include "record/test_scene.h"

#include "fleetbed/scenario/run_params.h"
#include "fleetbed/scenario/scenario_loader.h"

#include <gtest/gtest.h>

#define STB_IMAGE_IMPLEMENTATION
#include <stb_image.h>

#include <cstdlib>
#include <memory>

namespace fleetbed::renders {
namespace {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
  Color at(const Vec2& pixel) const {
    const int c = static_cast<int>(pixel.x()), r = static_cast<int>(pixel.y());
    const size_t i =
        (static_cast<size_t>(r) * static_cast<size_t>(width) + static_cast<size_t>(c)) * 3;
    return {rgb[i], rgb[i + 1], rgb[i + 2], 255};
  }
};

Image read_png(const std::string& path) {
  Image img;
  int channels = 0;
  unsigned char* data = stbi_load(path.c_str(), &img.width, &img.height, &channels, 3);
  if (data == nullptr) return img;
  img.rgb.assign(data, data + static_cast<size_t>(img.width) * static_cast<size_t>(img.height) * 3);
  stbi_image_free(data);
  return img;
}

::testing::AssertionResult same_color(const Color& got, const Color& want) {
  if (got.r == want.r && got.g == want.g && got.b == want.b) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "got (" << int(got.r) << "," << int(got.g) << "," << int(got.b) << "), want ("
         << int(want.r) << "," << int(want.g) << "," << int(want.b) << ")";
}

class SceneRenderTest : public ::testing::Test {
 protected:
  static constexpr int kWidth = 320, kHeight = 240;

  void SetUp() override {
    std::string error;
    context_ = create_offscreen_context(kWidth, kHeight, error);
    ASSERT_NE(context_, nullptr) << error;
  }

  // Draws the frame at time t and returns the PNG read back from disk.
  Image render_frame_png(const SceneData& scene, const View& view, double t) {
    const Picture picture = build_frame_picture(scene, view, t);
    std::string error;
    EXPECT_TRUE(paint_picture(*context_, picture, error)) << error;
    std::vector<std::uint8_t> rgb;
    EXPECT_TRUE(read_framebuffer_rgb(*context_, rgb, error)) << error;
    const std::string path = dir_.file("frame.png");
    write_png(path, kWidth, kHeight, rgb);
    return read_png(path);
  }

  // Draws the plan figure and returns the PNG read back from disk.
  Image render_plan_png(const SceneData& scene, const View& view) {
    std::string error;
    EXPECT_TRUE(paint_picture(*context_, build_plan_figure(scene, view), error)) << error;
    std::vector<std::uint8_t> rgb;
    EXPECT_TRUE(context_->read_rgb(rgb, error)) << error;
    const std::string path = dir_.file("plan.png");
    write_png(path, kWidth, kHeight, rgb);
    return read_png(path);
  }

  test::TempDir dir_{"scene_render_test"};
  std::unique_ptr<GlContext> context_;
};

TEST(OffscreenContext, RendersWithoutDisplay) {
  // ctest already runs with DISPLAY empty; unset it here too so that running the binary
  // from a desktop shell tests the same thing.
  ::unsetenv("DISPLAY");
  ::unsetenv("WAYLAND_DISPLAY");
  std::string error;
  auto context = create_offscreen_context(64, 48, error);
  ASSERT_NE(context, nullptr) << error;
  EXPECT_NE(
      context->description().find(default_gl_backend() == GlBackend::osmesa ? "OSMesa" : "EGL"),
      std::string::npos)
      << context->description();
  Picture picture;
  picture.width = 64;
  picture.height = 48;
  picture.background = {10, 20, 30, 255};
  ASSERT_TRUE(paint_picture(*context, picture, error)) << error;
  std::vector<std::uint8_t> rgb;
  ASSERT_TRUE(context->read_rgb(rgb, error)) << error;
  ASSERT_EQ(rgb.size(), 64u * 48u * 3u);
  EXPECT_EQ(rgb[0], 10);
  EXPECT_EQ(rgb[1], 20);
  EXPECT_EQ(rgb[2], 30);
}

TEST(OffscreenContext, WrongPictureSizeIsAnError) {
  std::string error;
  auto context = create_offscreen_context(32, 32, error);
  ASSERT_NE(context, nullptr) << error;
  Picture picture;
  picture.width = 16;
  picture.height = 32;
  EXPECT_FALSE(paint_picture(*context, picture, error));
  EXPECT_NE(error.find("16x32"), std::string::npos) << error;
  EXPECT_EQ(create_offscreen_context(0, 10, error), nullptr);
}

TEST_F(SceneRenderTest, PixelsAreWhereTheWorldPutsThem) {
  const test::TestRun run = test::make_test_run();
  const SceneData scene = make_scene_data(run.scenario, run.plan, run.trace, run.collisions);
  const View view = scene_view(scene, kWidth, kHeight, 0.05);
  const double t = 1.0;
  const Image img = render_frame_png(scene, view, t);
  ASSERT_EQ(img.width, kWidth);
  ASSERT_EQ(img.height, kHeight);

  // The centre of the circle obstacle has the obstacle colour.
  EXPECT_TRUE(same_color(img.at(view.to_pixel(Vec2(0, 0))), palette::obstacle_fill));
  // The box at the top of the world is at the top of the PNG; its mirror image is empty.
  const Vec2 top = view.to_pixel(Vec2(0, 8));
  EXPECT_LT(top.y(), kHeight / 4.0);
  EXPECT_TRUE(same_color(img.at(top), palette::obstacle_fill));
  EXPECT_TRUE(same_color(img.at(view.to_pixel(Vec2(0, -8))), palette::background));
  // Background elsewhere.
  EXPECT_TRUE(same_color(img.at(view.to_pixel(Vec2(7, 0))), palette::background));
  EXPECT_TRUE(same_color(img.at(view.to_pixel(Vec2(-5, 8))), palette::background));

  // Each vehicle's body is where its pose at t puts it (just behind the centre, where
  // neither wheels nor heading mark are), and not where it was at the start.
  for (size_t i = 0; i < scene.vehicles.size(); ++i) {
    const VehicleState s = vehicle_state_at(scene, i, t);
    const Vec2 back =
        s.pose.position() - 0.2 * Vec2(std::cos(s.pose.heading), std::sin(s.pose.heading));
    EXPECT_TRUE(same_color(img.at(view.to_pixel(back)), vehicle_color(i))) << "vehicle " << i;
  }
  const VehicleSpec& alpha = run.scenario.vehicles[0];
  EXPECT_FALSE(same_color(img.at(view.to_pixel(alpha.start.position())), vehicle_color(0)));
}

TEST_F(SceneRenderTest, FrameMatchesThePoseAtItsTime) {
  const test::TestRun run = test::make_test_run();
  const SceneData scene = make_scene_data(run.scenario, run.plan, run.trace, run.collisions);
  const View view = scene_view(scene, kWidth, kHeight, 0.05);
  // Halfway between two trace samples, the body is drawn at the interpolated position.
  const double t = 2.05;
  const VehicleState s = vehicle_state_at(scene, 0, t);
  const auto& track = scene.vehicles[0].track;
  EXPECT_NEAR(s.pose.x, 0.5 * (track[20].x + track[21].x), 1e-9);
  const Image img = render_frame_png(scene, view, t);
  EXPECT_TRUE(
      same_color(img.at(view.to_pixel(s.pose.position() - Vec2(0.2, 0))), vehicle_color(0)));
}

TEST_F(SceneRenderTest, DirectReadMatchesGlReadPixels) {
  const test::TestRun run = test::make_test_run();
  const SceneData scene = make_scene_data(run.scenario, run.plan, run.trace, run.collisions);
  std::string error;
  ASSERT_TRUE(paint_picture(
      *context_, build_frame_picture(scene, scene_view(scene, kWidth, kHeight, 0.05), 1.5), error))
      << error;
  std::vector<std::uint8_t> direct, generic;
  ASSERT_TRUE(context_->read_rgb(direct, error)) << error;
  ASSERT_TRUE(read_framebuffer_rgb(*context_, generic, error)) << error;
  EXPECT_EQ(direct, generic);
}

// Thesis cases 5 and 6 have no walls: their extent is the obstacle and the footprints at
// start and goal. Plans that detour 5 m round the obstacle leave that extent; the plan
// figure must still show every waypoint (it used to fit the scenario's extent only).
TEST_F(SceneRenderTest, PlanFigureFitsDetoursOfUnwalledThesisCases) {
  for (const char* name : {"thesis-case-5", "thesis-case-6"}) {
    const std::string path = std::string(FLEETBED_SOURCE_DIR) + "/scenarios/" + name + ".yaml";
    const ScenarioLoad load = load_scenario_file(path);
    ASSERT_TRUE(load.ok()) << path;
    const Scenario& scenario = *load.scenario;
    ASSERT_FALSE(scenario.world.bounds.has_value()) << name;
    std::vector<Trajectory> plans;
    for (size_t i = 0; i < scenario.vehicles.size(); ++i) {
      const VehicleSpec& v = scenario.vehicles[i];
      Trajectory tr;
      tr.vehicle = v.name;
      tr.dt = 0.5;
      const double side = i % 2 == 0 ? 5.0 : -5.0;  // one above, one below the obstacle
      for (int k = 0; k <= 20; ++k) {
        const double f = k / 20.0;
        const Vec2 on_line = v.start.position() + f * (v.goal.position() - v.start.position());
        tr.points.push_back(on_line + Vec2(0.0, side * std::sin(3.14159265358979 * f)));
      }
      plans.push_back(tr);
    }
    const SceneData scene = make_scene_data(scenario, plans, Trace{}, {});
    const View view = scene_view(scene, kWidth, kHeight, 0.05, true);
    const View old_view =
        fit_view(scenario_extent(scenario), kWidth, kHeight, 0.05, view.reserved_right);
    const Image img = render_plan_png(scene, view);
    bool any_clipped_before = false;
    for (const Trajectory& tr : plans)
      for (const Vec2& p : tr.points) {
        const Vec2 px = view.to_pixel(p), old_px = old_view.to_pixel(p);
        any_clipped_before = any_clipped_before || old_px.y() < 0.0 || old_px.y() >= kHeight;
        ASSERT_GE(px.x(), 0.0) << name;
        ASSERT_LT(px.x(), kWidth - view.reserved_right) << name;
        ASSERT_GE(px.y(), 0.0) << name;
        ASSERT_LT(px.y(), kHeight) << name;
        // A waypoint dot is drawn there: not the background.
        EXPECT_FALSE(same_color(img.at(px), palette::background)) << name << " at " << px.y();
      }
    EXPECT_TRUE(any_clipped_before) << name << ": the detours do not test the extent";
  }
}

TEST(SceneData, ViolationsAndFrameTiming) {
  const test::TestRun run = test::make_test_run();
  const SceneData scene = make_scene_data(run.scenario, run.plan, run.trace, run.collisions);
  ASSERT_EQ(scene.vehicles.size(), 2u);
  EXPECT_TRUE(scene.vehicles[0].violations.empty());
  // The bump at waypoint 5 of bravo is sharper than the agv's turning radius allows.
  EXPECT_FALSE(scene.vehicles[1].violations.empty());
  EXPECT_DOUBLE_EQ(scene.end_time, 4.0);
  EXPECT_EQ(frame_count(scene, 30.0), 121);  // t = 0, 1/30, ..., 4
  EXPECT_EQ(frame_count(scene, 10.0), 41);
  // An end time no run can reach counts as the longest run (no overflow of the count).
  SceneData endless = scene;
  endless.end_time = 1e300;
  EXPECT_EQ(frame_count(endless, 1000.0), static_cast<int>(limits::kMaxSimDuration * 1000.0) + 1);
}

TEST(View, FitsTheWorldAndKeepsTheAspect) {
  Bounds b{Vec2(0, 0), Vec2(20, 10)};
  const View v = fit_view(b, 400, 400, 0.0);
  EXPECT_DOUBLE_EQ(v.pixels_per_metre, 20.0);
  EXPECT_NEAR(v.to_pixel(Vec2(0, 10)).x(), 0.0, 1e-9);
  EXPECT_NEAR(v.to_pixel(Vec2(0, 10)).y(), 100.0,
              1e-9);  // top of the world, 100 px below the frame top
  const Vec2 back = v.to_world(v.to_pixel(Vec2(3, 4)));
  EXPECT_NEAR(back.x(), 3.0, 1e-12);
  EXPECT_NEAR(back.y(), 4.0, 1e-12);
}

}  // namespace
}  // namespace fleetbed::renders
