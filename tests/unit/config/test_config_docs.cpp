// SPDX-License-Identifier: MIT
// docs/config.md is the table rendered by config_reference_markdown(), so it cannot drift.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "demcp/config/generate_docs.hpp"
#include "demcp/config/schema.hpp"

namespace demcp {
namespace {

TEST(ConfigDocs, ReferenceListsEveryKey) {
  const std::string markdown = config_reference_markdown();
  for (const ParamSpec& spec : parameter_table()) {
    EXPECT_NE(markdown.find("| `" + spec.key + "` |"), std::string::npos) << spec.key;
  }
}

TEST(ConfigDocs, CommittedFileIsUpToDate) {
  const char* source_dir = std::getenv("DEMCP_SOURCE_DIR");
  ASSERT_NE(source_dir, nullptr) << "DEMCP_SOURCE_DIR is not set; run this test through ctest";
  const std::string path = std::string(source_dir) + "/docs/config.md";
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_TRUE(in.good() && text.str() == config_reference_markdown())
      << path << " is out of date with src/demcp/config/parameters.cpp; regenerate it:\n"
      << "  cmake --build <build> --target demcp_config_docs && "
         "<build>/src/demcp/config/demcp_config_docs docs/config.md";
}

}  // namespace
}  // namespace demcp
