// SPDX-License-Identifier: MIT
// demcp_config_docs [OUTPUT]: writes docs/config.md (or stdout) from the parameter table.
#include <fstream>
#include <iostream>

#include "demcp/config/generate_docs.hpp"

int main(int argc, char** argv) {
  const std::string markdown = demcp::config_reference_markdown();
  if (argc < 2) {
    std::cout << markdown;
    return 0;
  }
  std::ofstream out(argv[1], std::ios::binary);
  out << markdown;
  if (!out) {
    std::cerr << "demcp_config_docs: cannot write '" << argv[1] << "'\n";
    return 1;
  }
  return 0;
}
