// `fleetbed keys --generators` lists every generator with every key of its table
// (generator_keys(), the visit_fields() table behind `--set`) and its default.
#include "commands.h"

#include "fleetbed/scenario/generators.h"

#include <gtest/gtest.h>

#include <string>

namespace fleetbed {
namespace {

TEST(GeneratorKeysMarkdown, ListsEveryGeneratorKeyWithItsDefault) {
  const std::string md = app::generator_keys_markdown();
  for (const std::string& kind : generator_names()) {
    EXPECT_NE(md.find("### `" + kind + "` (default 4 vehicles)"), std::string::npos) << kind;
    for (const GeneratorKey& k : generator_keys(kind))
      EXPECT_NE(md.find("| `" + k.key + "` | " + k.default_value + " | " + k.doc + " |"),
                std::string::npos)
          << kind << "." << k.key;
  }
  EXPECT_NE(md.find("| `walls` | true |"), std::string::npos) << "walls is a switch";
}

}  // namespace
}  // namespace fleetbed
