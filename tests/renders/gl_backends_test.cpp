// The two GL contexts: choosing one, a backend the build lacks, and the same frames drawn
// by OSMesa and by surfaceless EGL (both Mesa's llvmpipe).
#include "fleetbed/renders/gl_context.h"
#include "fleetbed/renders/gl_painter.h"
#include "fleetbed/renders/plots.h"
#include "fleetbed/renders/scene_data.h"
#include "fleetbed/renders/scene_pictures.h"
#include "record/test_scene.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>

namespace fleetbed::renders {
namespace {

TEST(GlBackend, NamesRoundTripAndOtherTextIsRefused) {
  for (GlBackend b : {GlBackend::osmesa, GlBackend::egl}) {
    GlBackend parsed = b == GlBackend::egl ? GlBackend::osmesa : GlBackend::egl;
    ASSERT_TRUE(parse_gl_backend(gl_backend_name(b), parsed));
    EXPECT_EQ(parsed, b);
  }
  GlBackend b = GlBackend::egl;
  EXPECT_FALSE(parse_gl_backend("EGL", b));
  EXPECT_FALSE(parse_gl_backend("vulkan", b));
  EXPECT_FALSE(parse_gl_backend("", b));
  EXPECT_EQ(b, GlBackend::egl);
}

TEST(GlBackend, DefaultIsOsmesaWhenBuiltAndEveryBackendCreatesOrSaysItIsMissing) {
  EXPECT_TRUE(gl_backend_available(default_gl_backend()));
  if (gl_backend_available(GlBackend::osmesa)) {
    EXPECT_EQ(default_gl_backend(), GlBackend::osmesa);
  }
  for (GlBackend b : {GlBackend::osmesa, GlBackend::egl}) {
    std::string error;
    auto context = create_offscreen_context(b, 64, 48, error);
    if (gl_backend_available(b)) {
      ASSERT_NE(context, nullptr) << gl_backend_name(b) << ": " << error;
      EXPECT_EQ(context->backend(), b);
      EXPECT_NE(context->description().find(b == GlBackend::egl ? "EGL" : "OSMesa"),
                std::string::npos)
          << context->description();
    } else {
      EXPECT_EQ(context, nullptr);
      EXPECT_NE(error.find(std::string("no ") + gl_backend_name(b)), std::string::npos) << error;
    }
  }
}

// Every pixel of the frames, figures and plots that `backend` draws.
std::vector<std::vector<std::uint8_t>> draw_all(GlBackend backend, int width, int height) {
  const test::TestRun run = test::make_test_run();
  const SceneData scene = make_scene_data(run.scenario, run.plan, run.trace, run.collisions);
  std::vector<Picture> pictures;
  const View view = scene_view(scene, width, height, 0.05);
  for (double t : {0.0, 1.0, 2.5, 4.0}) pictures.push_back(build_frame_picture(scene, view, t));
  pictures.push_back(build_plan_figure(scene, scene_view(scene, width, height, 0.05, true)));
  pictures.push_back(build_plot_picture(curvature_plot(scene), width, height));
  std::string error;
  auto context = create_offscreen_context(backend, width, height, error);
  EXPECT_NE(context, nullptr) << error;
  std::vector<std::vector<std::uint8_t>> images;
  if (!context) return images;
  for (const Picture& picture : pictures) {
    std::vector<std::uint8_t> rgb;
    EXPECT_TRUE(paint_picture(*context, picture, error)) << error;
    EXPECT_TRUE(context->read_rgb(rgb, error)) << error;
    std::vector<std::uint8_t> generic;  // the context's own read-back is glReadPixels'
    EXPECT_TRUE(read_framebuffer_rgb(*context, generic, error)) << error;
    EXPECT_EQ(rgb, generic) << gl_backend_name(backend);
    images.push_back(rgb);
  }
  return images;
}

// Both contexts are the same rasteriser (llvmpipe of one Mesa build) fed the same calls,
// but into different framebuffers: OSMesa's RGBA buffer in client memory, EGL's RGBA8
// renderbuffer. llvmpipe blends the two by different code paths, whose rounding differs by
// one level at partly covered pixels (anti-aliased line and glyph edges, measured with
// Mesa 22.3.6); filled shapes, where nothing is blended, are identical. The bound: every
// channel within 1 level, and at most 2 % of the pixels touched at all. A wrong transform,
// colour or glyph moves far more pixels by far more.
TEST(GlBackend, OsmesaAndEglDrawTheSamePixels) {
  if (!gl_backend_available(GlBackend::osmesa) || !gl_backend_available(GlBackend::egl))
    GTEST_SKIP() << "this build has only " << gl_backend_name(default_gl_backend());
  for (const auto& [w, h] : {std::pair{320, 240}, std::pair{640, 360}}) {
    const auto osmesa = draw_all(GlBackend::osmesa, w, h);
    const auto egl = draw_all(GlBackend::egl, w, h);
    ASSERT_EQ(osmesa.size(), egl.size());
    for (size_t i = 0; i < osmesa.size(); ++i) {
      ASSERT_EQ(osmesa[i].size(), egl[i].size());
      size_t differing = 0;
      int worst = 0;
      for (size_t k = 0; k < osmesa[i].size(); ++k) {
        const int d = std::abs(int(osmesa[i][k]) - int(egl[i][k]));
        differing += d > 0 ? 1 : 0;
        worst = std::max(worst, d);
      }
      EXPECT_LE(worst, 1) << "picture " << i << " at " << w << "x" << h;
      EXPECT_LE(differing, osmesa[i].size() / 50) << "picture " << i << " at " << w << "x" << h;
    }
  }
}

}  // namespace
}  // namespace fleetbed::renders
