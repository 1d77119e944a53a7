// summary.png of a batch: the rate bars' heights read back from the pixels match the
// numbers (hand-made ones, and summary.json of a real `fleetbed batch`), the histogram
// counts, and the bar groups of generator and file batches.
#include "fleetbed/renders/batch_figures.h"
#include "fleetbed/renders/gl_painter.h"
#include "record/test_scene.h"
#include "render_options.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#define STB_IMAGE_IMPLEMENTATION
#include <stb_image.h>

#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace fleetbed::renders {
namespace {

struct Rgb {
  int width = 0, height = 0;
  std::vector<std::uint8_t> data;
  bool is(int x, int y, const Color& c) const {
    const size_t i = (static_cast<size_t>(y) * static_cast<size_t>(width) + x) * 3;
    return data[i] == c.r && data[i + 1] == c.g && data[i + 2] == c.b;
  }
};

Rgb read_png(const std::string& path) {
  Rgb img;
  int channels = 0;
  unsigned char* pixels = stbi_load(path.c_str(), &img.width, &img.height, &channels, 3);
  if (pixels == nullptr) return img;
  img.data.assign(pixels, pixels + static_cast<size_t>(img.width) * img.height * 3);
  stbi_image_free(pixels);
  return img;
}

// The rate a bar shows, read from the pixels: the top of the run of the bar's colour
// upward from the axis (whose line, drawn over the bars' feet, is skipped: up to 3 px) in a
// column 2 px inside the bar's left edge (clear of the whisker, drawn on the centre line
// with caps across the middle half), as a share of the chart's height of rate 1.
double measured_rate(const Rgb& img, const RateChartLayout& layout, const BarPlace& bar) {
  const Color color = bar.collision ? batch_palette::collision : batch_palette::success;
  const int x = static_cast<int>(bar.x0) + 2;
  const int bottom = static_cast<int>(std::ceil(layout.zero_y - 0.5)) - 1;
  int y = bottom;
  while (y > bottom - 3 && !img.is(x, y, color)) --y;
  if (!img.is(x, y, color)) return 0.0;
  while (y > 0 && img.is(x, y - 1, color)) --y;
  return (layout.zero_y - y) / (layout.zero_y - layout.one_y);
}

void expect_bars_match(const Rgb& img, const BatchFigureData& data) {
  const RateChartLayout layout = rate_chart_layout(data, img.width, img.height);
  ASSERT_EQ(layout.bars.size(), 2 * data.groups.size());
  const double one_px = 1.0 / (layout.zero_y - layout.one_y);
  for (const BarPlace& bar : layout.bars) {
    const RateGroup& g = data.groups[bar.group];
    const double want = bar.collision ? g.collision.rate : g.success.rate;
    EXPECT_NEAR(measured_rate(img, layout, bar), want, 1.01 * one_px)
        << g.label << (bar.collision ? " collision" : " success");
  }
}

TEST(BatchFigures, BarHeightsAreTheRates) {
  BatchFigureData data;
  data.title = "hand-made";
  data.groups = {{"a", {1, 4, 0.25, 0.05, 0.70}, {2, 4, 0.5, 0.15, 0.85}},
                 {"b", {10, 10, 1.0, 0.72, 1.0}, {0, 10, 0.0, 0.0, 0.28}},
                 {"c", {3, 7, 3.0 / 7.0, 0.16, 0.75}, {7, 7, 1.0, 0.65, 1.0}}};
  data.planning_s = {0.1, 0.2, 0.2, 0.9};
  const test::TempDir dir("batch_figures_test");
  std::string context;
  const std::string path = dir.file("summary.png");
  ASSERT_EQ(write_batch_summary_png(data, path, 1280, 720, default_gl_backend(), context), "");
  EXPECT_FALSE(context.empty());
  const Rgb img = read_png(path);
  ASSERT_EQ(img.width, 1280);
  ASSERT_EQ(img.height, 720);
  expect_bars_match(img, data);
}

TEST(BatchFigures, HistogramCountsEveryValueOnce) {
  // Bins of 0.5 s over [0, 1]: 0 and 0.2 in the first, 0.5 and both 1.0 (the largest, in
  // the last bin) in the second.
  const Histogram h = planning_time_histogram({0.0, 0.2, 0.5, 1.0, 1.0}, 2);
  EXPECT_DOUBLE_EQ(h.bin_width, 0.5);
  EXPECT_EQ(h.counts, (std::vector<long>{2, 3}));
  const Histogram zeros = planning_time_histogram({0.0, 0.0}, 3);
  EXPECT_DOUBLE_EQ(zeros.bin_width, 1.0);
  EXPECT_EQ(zeros.counts, (std::vector<long>{2, 0, 0}));
}

sim::RunRow row(long index, const std::string& scenario, bool success, int collisions) {
  sim::RunRow r;
  r.index = index;
  r.scenario = scenario;
  r.status = "completed";
  r.success = success;
  r.collisions = collisions;
  return r;
}

TEST(BatchFigures, GroupsAreTheGeneratorOrTheInstanceFolders) {
  const std::vector<sim::RunRow> rows = {row(0, "sets/a/1.yaml", true, 0),
                                         row(1, "sets/b/1.yaml", false, 1),
                                         row(2, "sets/a/2.yaml", false, 2)};
  const auto by_folder = app::batch_groups(rows, nlohmann::json::object());
  ASSERT_EQ(by_folder.size(), 3u);
  EXPECT_EQ(by_folder[0].label, "all runs");
  EXPECT_EQ(by_folder[0].rows.size(), 3u);
  EXPECT_EQ(by_folder[1].label, "a");
  EXPECT_EQ(by_folder[1].rows.size(), 2u);
  EXPECT_EQ(by_folder[2].label, "b");
  nlohmann::json summary;
  summary["batch"]["source"]["generator"] = "antipodal";
  const auto generated = app::batch_groups(rows, summary);
  ASSERT_EQ(generated.size(), 1u);
  EXPECT_EQ(generated[0].label, "antipodal");
  const auto one_set = app::batch_groups({rows[0], rows[2]}, nlohmann::json::object());
  ASSERT_EQ(one_set.size(), 1u);
  EXPECT_EQ(one_set[0].label, "a");
}

RateBar bar_of(const nlohmann::json& p) {
  return {p["count"].get<long>(), p["runs"].get<long>(), p["rate"].get<double>(),
          p["wilson95"][0].get<double>(), p["wilson95"][1].get<double>()};
}

// A real batch: summary.png exists beside summary.json and its bars are summary.json's.
TEST(BatchFigures, BatchCommandWritesSummaryPngMatchingSummaryJson) {
  const test::TempDir dir("batch_figures_cli");
  const std::string out = dir.file("batch");
  const std::string command = std::string(FLEETBED_BINARY_DIR) +
                              "/app/fleetbed batch --generator antipodal:vehicles=2 --count 6 "
                              "--planner straight -q -j 2 --out '" +
                              out + "' > '" + dir.file("log") + "' 2>&1";
  const int rc = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(rc) && WEXITSTATUS(rc) == 0) << command;
  std::ifstream in(out + "/summary.json");
  const nlohmann::json summary = nlohmann::json::parse(in);
  const Rgb img = read_png(out + "/summary.png");
  ASSERT_EQ(img.width, 1280);
  BatchFigureData data;
  data.groups = {{"antipodal", bar_of(summary["success"]), bar_of(summary["collision"])}};
  expect_bars_match(img, data);
  std::ifstream log(dir.file("log"));
  std::stringstream text;
  text << log.rdbuf();
  EXPECT_NE(text.str().find("summary.png"), std::string::npos) << text.str();
}

}  // namespace
}  // namespace fleetbed::renders
