// scenarios/README.md documents every key the loader reads, with the code's defaults.
#include "commands.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

TEST(ScenariosReadme, KeyTablesMatchTheCode) {
  std::ifstream in(std::string(FLEETBED_SOURCE_DIR) + "/scenarios/README.md");
  ASSERT_TRUE(in) << "scenarios/README.md is missing";
  std::stringstream text;
  text << in.rdbuf();
  const std::string doc = text.str();
  const std::string begin = "<!-- keys:begin -->\n";
  const std::string end = "<!-- keys:end -->";
  const size_t b = doc.find(begin);
  const size_t e = doc.find(end);
  ASSERT_NE(b, std::string::npos);
  ASSERT_NE(e, std::string::npos);
  const std::string documented = doc.substr(b + begin.size(), e - b - begin.size());
  EXPECT_EQ(documented, fleetbed::app::scenario_keys_markdown())
      << "scenarios/README.md is out of date: run tools/update-keys-doc.sh";
}
