// SPDX-License-Identifier: MIT
// demcp texture FRAME.vtu: the subcommand, its options, and what runs it once the arguments are parsed.
#pragma once
#include <CLI/CLI.hpp>

#include <functional>

namespace demcp::cli {

struct TextureCommand {
  CLI::App* app;
  std::function<int()> execute;
};

TextureCommand add_texture_command(CLI::App& app);

}  // namespace demcp::cli
