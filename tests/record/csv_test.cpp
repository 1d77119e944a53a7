// The one CSV quoting rule (engine/src/record/csv.cpp) and the name cells of plan.csv and
// trace.csv that use it: a name a spreadsheet would take for a formula is quoted, and the
// readers give the name back.
#include "fleetbed/record/csv.h"
#include "fleetbed/record/output.h"
#include "record/test_scene.h"

#include <gtest/gtest.h>

namespace fleetbed {
namespace {

TEST(CsvCell, QuotesFormulaLikeTextCommasAndQuotes) {
  EXPECT_EQ(csv_cell("agv1"), "agv1");
  EXPECT_EQ(csv_cell("a-b=c"), "a-b=c");  // only the first character can start a formula
  EXPECT_EQ(csv_cell(""), "");
  EXPECT_EQ(csv_cell("=HYPERLINK(\"x\")"), "\"'=HYPERLINK(\"\"x\"\")\"");
  EXPECT_EQ(csv_cell("+1"), "\"'+1\"");
  EXPECT_EQ(csv_cell("-agv"), "\"'-agv\"");
  EXPECT_EQ(csv_cell("@SUM(A1)"), "\"'@SUM(A1)\"");
  EXPECT_EQ(csv_cell("\tcmd"), "\"'\tcmd\"");
  EXPECT_EQ(csv_cell("'quoted"), "\"''quoted\"");  // its own apostrophe kept on reading
  EXPECT_EQ(csv_cell("it's"), "it's");
  EXPECT_EQ(csv_cell("odd, name"), "\"odd, name\"");
  EXPECT_EQ(csv_cell("two\nlines"), "two lines");
}

TEST(CsvCell, SplitGivesTheCellsBack) {
  const std::vector<std::string> texts = {"=1+2", "plain", "",     "with, comma", "say \"hi\"", "-",
                                          "@",    "'",     "''=x", "it's",        "\t"};
  std::string line;
  for (const std::string& t : texts) line += (line.empty() ? "" : ",") + csv_cell(t);
  std::vector<std::string> cells;
  ASSERT_TRUE(split_csv_line(line, cells));
  EXPECT_EQ(cells, texts);
  EXPECT_FALSE(split_csv_line("\"open,1", cells));
  // An unquoted apostrophe is text (a file written by hand), only csv_cell()'s is removed.
  ASSERT_TRUE(split_csv_line("'a,\"'b\"", cells));
  EXPECT_EQ(cells, (std::vector<std::string>{"'a", "b"}));
}

TEST(CsvCell, FormulaLikeVehicleNamesAreQuotedInPlanAndTraceAndReadBack) {
  test::TestRun run = test::make_test_run(5, 0.1);
  const std::vector<std::string> names = {"=cmd|' /C calc'!A0", "@agv"};
  for (size_t r = 0; r < names.size(); ++r) {
    run.scenario.vehicles[r].name = names[r];
    run.plan[r].vehicle = names[r];
  }
  PlanResult plan;
  plan.trajectories = run.plan;
  const std::string plan_text = plan_csv(run.scenario, plan);
  EXPECT_NE(plan_text.find("\n\"'=cmd|' /C calc'!A0\",0,"), std::string::npos) << plan_text;
  EXPECT_NE(plan_text.find("\n\"'@agv\",0,"), std::string::npos) << plan_text;
  const auto plan_back = parse_plan_csv(plan_text);
  ASSERT_TRUE(plan_back.ok()) << plan_back.error;
  ASSERT_EQ(plan_back.value.size(), 2u);
  EXPECT_EQ(plan_back.value[0].vehicle, names[0]);
  EXPECT_EQ(plan_back.value[1].vehicle, names[1]);

  const std::string trace_text = trace_csv(run.trace, names);
  EXPECT_NE(trace_text.find(",\"'=cmd|' /C calc'!A0\","), std::string::npos) << trace_text;
  EXPECT_NE(trace_text.find(",\"'@agv\","), std::string::npos) << trace_text;
  EXPECT_EQ(trace_text.find(",=cmd"), std::string::npos);
  const auto trace_back = parse_trace_csv(trace_text, names);
  ASSERT_TRUE(trace_back.ok()) << trace_back.error;
  EXPECT_EQ(trace_back.value.size(), run.trace.size());
}

}  // namespace
}  // namespace fleetbed
