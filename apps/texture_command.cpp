// SPDX-License-Identifier: MIT
// demcp texture FRAME.vtu (docs/texture.md): fibre fractions, pole figures and the inverse pole figure
// of the tensile axis of a frame's gauge section, to texture.json and a PNG.
#include "commands.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "demcp/io/atomic_file.hpp"
#include "demcp/simulation/frame_texture.hpp"
#include "demcp/util/error.hpp"
#include "demcp/util/locations.hpp"

namespace demcp::cli {

namespace fs = std::filesystem;

namespace {

struct TextureArgs {
  std::string frame, out, axis = "z", gauge;
  bool force = false, quiet = false;
};

double gauge_end(const std::string& text, const std::string& gauge) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v))
    throw InputError("--gauge " + gauge + ": expected FROM:TO, two lengths in metres (e.g. --gauge=-8e-3:8e-3)");
  return v;
}

std::array<double, 2> parse_gauge(const std::string& gauge) {
  const auto colon = gauge.find(':');
  if (colon == std::string::npos)
    throw InputError("--gauge " + gauge + ": expected FROM:TO, two lengths in metres (e.g. --gauge=-8e-3:8e-3)");
  const double from = gauge_end(gauge.substr(0, colon), gauge), to = gauge_end(gauge.substr(colon + 1), gauge);
  if (!(from < to)) throw InputError("--gauge " + gauge + ": FROM must be below TO");
  return {from, to};
}

int texture(const TextureArgs& a) {
  const fs::path frame = a.frame;
  const fs::path png = a.out.empty() ? frame.parent_path() / (frame.stem().string() + "_texture.png") : fs::path(a.out);
  if (png.extension() != ".png")
    throw InputError("--out " + png.string() + ": the figure must be a .png file (its .json goes beside it)");
  const fs::path json = fs::path(png).replace_extension(".json");
  TextureOptions o;
  o.axis = a.axis[0];
  if (!a.gauge.empty()) o.gauge = parse_gauge(a.gauge);
  check_result_file(json, {frame}, a.force, "texture: output");
  check_result_file(png, {frame}, a.force, "texture: output");
  const FrameTexture t = frame_texture(frame, o);
  if (a.force) write_file_atomically(json, texture_json(frame, t, o));
  else write_new_file_atomically(json, texture_json(frame, t, o));
  std::cout << fmt::format("{}: {} elements in the gauge section (of {}), {:g} to {:g} m along {}: {}\n",
                           frame.string(), t.elements, t.frame_elements, t.gauge_from, t.gauge_to, o.axis,
                           t.gauge_chosen_by)
            << fmt::format(
                   "fibre fractions (tensile axis {} within {:g} deg): <100> {:.4f}, <110> {:.4f}, <111> {:.4f}; "
                   "random texture: <100> {:.4f}, <110> {:.4f}, <111> {:.4f}\n",
                   o.axis, o.fibre_tolerance * 180 / M_PI, t.fibre[0], t.fibre[1], t.fibre[2], t.random_fibre[0],
                   t.random_fibre[1], t.random_fibre[2])
            << fmt::format(
                   "maximum density: {{100}} {:.3g}, {{110}} {:.3g}, {{111}} {:.3g} m.r.d., inverse pole figure "
                   "{:.3g} m.r.d.; {}\n",
                   t.pole_figures[0].max(), t.pole_figures[1].max(), t.pole_figures[2].max(),
                   t.inverse_pole_figure.max(), json.string());
  // A replaced figure goes first, so that a failed drawing never leaves one of another frame.
  if (a.force) fs::remove(png);
  // Absolute paths, so that neither is ever taken for an option of the script.
  const std::string why_not =
      run_plot_script("plot_texture.py", {fs::absolute(json).string(), "--out", fs::absolute(png).string()}, a.quiet);
  if (why_not.empty()) std::cout << png.string() << "\n";
  else std::cerr << "demcp: note: " << png.string() << " not written: " << why_not << "\n";
  return 0;
}

}  // namespace

Command add_texture_command(CLI::App& app) {
  auto a = std::make_shared<TextureArgs>();
  auto* cmd = app.add_subcommand(
      "texture",
      "Pole figures, inverse pole figure and fibre fractions of a frame's gauge section (crystal plasticity)");
  cmd->add_option("frame", a->frame, "Frame (.vtu written by demcp run with plasticity.model: slip)")->required();
  cmd->add_option("--out", a->out, "PNG to write, its .json beside it (default: beside FRAME, <FRAME>_texture.png)");
  cmd->add_option("--axis", a->axis, "Tensile axis, a sample axis (default z, the tensile rig's)")
      ->check(CLI::IsMember({"x", "y", "z"}));
  cmd->add_option("--gauge", a->gauge,
                  "The gauge section: elements whose position along the axis at the start of the run lies in FROM:TO "
                  "(m; --gauge=-8e-3:8e-3). Default: the middle half of the specimen's length (frames do not mark "
                  "the extensometer)");
  cmd->add_flag("--force", a->force, "Replace an earlier output PNG and JSON (never FRAME)");
  cmd->add_flag("--quiet", a->quiet, "No output from the plotting script");
  return {cmd, [a] { return texture(*a); }};
}

}  // namespace demcp::cli
