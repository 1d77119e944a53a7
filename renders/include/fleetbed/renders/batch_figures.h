#pragma once
/// \file batch_figures.h
/// The figure of a batch, summary.png: success and collision rate with their 95 % Wilson
/// intervals per group of runs (a generator, or a set of instance files) as a bar chart in
/// the upper part, and a histogram of planning time in the lower part. Built from plain
/// numbers (the app computes them from the batch's rows), drawn by the GL painter.

#include "fleetbed/renders/gl_context.h"
#include "fleetbed/renders/picture.h"

#include <string>
#include <vector>

namespace fleetbed::renders {

/// A proportion as summary.json writes it: count of runs, rate and Wilson interval.
struct RateBar {
  long count = 0;
  long runs = 0;
  double rate = 0.0;   ///< count / runs, in [0, 1]
  double lower = 0.0;  ///< 95 % Wilson lower bound
  double upper = 1.0;  ///< 95 % Wilson upper bound
};

/// The bars of one group.
struct RateGroup {
  std::string label;  ///< e.g. "antipodal", "all runs", an instance folder's name
  RateBar success;    ///< among the runs that are not invalid instances
  RateBar collision;  ///< among the executed runs
};

/// Everything summary.png shows.
struct BatchFigureData {
  std::string title;               ///< e.g. "batch out: 400 runs"
  std::vector<RateGroup> groups;   ///< left to right
  std::vector<double> planning_s;  ///< s, planning wall time of each run that planned
};

/// Colours of the bars (opaque, filled exactly: tests find them by pixel).
namespace batch_palette {
constexpr Color success{44, 160, 44, 255};
constexpr Color collision{214, 39, 40, 255};
constexpr Color histogram{31, 119, 180, 255};
}  // namespace batch_palette

/// Where one rate bar is drawn, px: [x0, x1) wide, from the rate's height down to the axis.
struct BarPlace {
  std::size_t group = 0;
  bool collision = false;  ///< false: the success bar
  double x0 = 0.0;
  double x1 = 0.0;
};

/// The rate chart's geometry in a `width` x `height` figure: rate 0 at y = `zero_y`, rate 1
/// at y = `one_y` (px, y down), the bars in group order (success then collision). The
/// Wilson whisker of a bar is drawn on its centre line, its caps across the middle half.
struct RateChartLayout {
  double zero_y = 0.0;
  double one_y = 0.0;
  std::vector<BarPlace> bars;
};
RateChartLayout rate_chart_layout(const BatchFigureData& data, int width, int height);

/// The histogram's bins: `bins` equal bins over [0, the largest time] (one bin of 1 s when
/// every time is 0), counts of the values per bin (the largest in the last bin).
struct Histogram {
  double bin_width = 1.0;  ///< s
  std::vector<long> counts;
};
Histogram planning_time_histogram(const std::vector<double>& values, int bins);

/// summary.png as a Picture of `width` x `height` px (overlay layer only).
Picture build_batch_summary_picture(const BatchFigureData& data, int width, int height);

/// Draws build_batch_summary_picture() at `width` x `height` with a `gl` context and writes
/// it to `path` as PNG (temporary name, then rename). Returns "" or the error; fills
/// `context` with the context's description.
std::string write_batch_summary_png(const BatchFigureData& data, const std::string& path, int width,
                                    int height, GlBackend gl, std::string& context);

}  // namespace fleetbed::renders
