// SPDX-License-Identifier: MIT
// Config input the reader must refuse rather than read past: a second YAML document, a key or section
// written twice in one map, a base: or config path that is a folder, a device or too large, and values
// outside the physical ranges of the table (overflowing counts, strengths and increments that overflow,
// probe strains that are no longer small). Each error names file:line:column (or --set) and the key.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "demcp/config/config.hpp"
#include "demcp/util/error.hpp"
#include "config_files.hpp"

namespace demcp {
namespace {

namespace fs = std::filesystem;

using ConfigFaults = test::ConfigFiles;
using test::input_error;

std::string load_error(const std::string& path) {
  return input_error([&] { load_config(path, {}); });
}

bool has(const std::string& message, const std::string& part) { return message.find(part) != std::string::npos; }

// Found by fuzz_config: yaml-cpp 0.7's LoadAll never returns on ",t", and Load reads it as an empty
// document, which ran the default config.
TEST_F(ConfigFaults, TextThatYamlReadsAsNothingIsRefusedAndNeverHangs) {
  const std::string comma = load_error(write("comma.yaml", ",t"));
  EXPECT_TRUE(has(comma, "comma.yaml:1:1:")) << comma;
  EXPECT_TRUE(has(comma, "no map of keys")) << comma;
  // Blank lines, comments and markers alone are an empty config: all defaults.
  EXPECT_NO_THROW(load_config(write("empty.yaml", "# defaults\n\n---\n...\n"), {}));
  // Content after an end marker is a second document.
  const std::string after_end = load_error(write("end.yaml", "name: a\n...\nname: b\n"));
  EXPECT_TRUE(has(after_end, "end.yaml:3:1:")) << after_end;
}

TEST_F(ConfigFaults, SecondDocumentIsRefusedAtItsMarker) {
  const std::string two = load_error(write("two.yaml", "name: a\nseed: 2\n---\nname: b\n"));
  EXPECT_TRUE(has(two, "two.yaml:3:1:")) << two;
  EXPECT_TRUE(has(two, "second YAML document")) << two;
  // An empty document after the marker is a second document too.
  EXPECT_TRUE(has(load_error(write("empty.yaml", "seed: 2\n---\n")), "empty.yaml:2:1:"));
  // A marker that opens the first document is ordinary YAML.
  EXPECT_EQ(load_config(write("one.yaml", "# header\n---\nseed: 3\n"), {}).get_int("seed"), 3);
}

TEST_F(ConfigFaults, SectionOrKeyWrittenTwiceInOneMapIsRefused) {
  const std::string section =
      load_error(write("s.yaml", "bonds:\n  modulus: 1e9\nseed: 1\nbonds:\n  shear_strength: 1e9\n"));
  EXPECT_TRUE(has(section, "s.yaml:4:1:")) << section;
  EXPECT_TRUE(has(section, "'bonds'")) << section;
  EXPECT_TRUE(has(section, "first at line 1")) << section;
  const std::string nested =
      load_error(write("n.yaml", "anisotropy:\n  normal:\n    aspect: 2\n  normal:\n    beta: 0\n"));
  EXPECT_TRUE(has(nested, "n.yaml:4:3:")) << nested;
  EXPECT_TRUE(has(nested, "'anisotropy.normal'")) << nested;
}

TEST_F(ConfigFaults, BaseAndConfigMustBeRegularFilesOfBoundedSize) {
  fs::create_directories(dir_ / "folder");
  const std::string folder = load_error(write("f.yaml", "seed: 1\nbase: folder\n"));
  EXPECT_TRUE(has(folder, "f.yaml:2:1:")) << folder;
  EXPECT_TRUE(has(folder, "'base'")) << folder;
  EXPECT_TRUE(has(folder, "folder, not a file")) << folder;
  // A device would be read for ever; it is refused before any byte is read.
  const std::string device = load_error(write("d.yaml", "base: /dev/zero\n"));
  EXPECT_TRUE(has(device, "d.yaml:1:1:")) << device;
  EXPECT_TRUE(has(device, "not a regular file")) << device;
  EXPECT_TRUE(has(load_error("/dev/zero"), "not a regular file"));
  EXPECT_TRUE(has(load_error((dir_ / "folder").string()), "folder, not a file"));
  // Larger than any config (the resolved one is about 12 kB): a megabyte and more of comments.
  const std::string big = load_error(write("big.yaml", std::string(1100000, '#') + "\nseed: 1\n"));
  EXPECT_TRUE(has(big, "big.yaml")) << big;
  EXPECT_TRUE(has(big, "bytes")) << big;
}

// --set KEY=VALUE on the defaults: the error names the argument and the key.
std::string set_error(const std::string& assignment) {
  return input_error([&] { default_config({assignment}); });
}

TEST(ConfigRanges, ValuesThatOverflowOrAreNotPhysicalAreRefused) {
  // A count that does not fit the grain index (it became one grain).
  EXPECT_TRUE(has(set_error("grains.count=2147483649"), "'grains.count'"));
  EXPECT_TRUE(has(set_error("elastic.max_iterations=1000000000000"), "'elastic.max_iterations'"));
  EXPECT_TRUE(has(set_error("checkpoint.keep=4294967297"), "'checkpoint.keep'"));
  // Increments above a doubling per reformation overflow the strengths (inf after one at 1e300).
  for (const char* key : {"hardening.self_increment", "hardening.neighbour_increment", "hardening.h0"})
    EXPECT_TRUE(has(set_error(std::string(key) + "=1e300"), std::string("'") + key + "'")) << key;
  EXPECT_NO_THROW(default_config({"hardening.self_increment=1"}));
  // Strengths far above any ideal strength overflow at the first increment.
  EXPECT_TRUE(has(set_error("bonds.tensile_strength=1e300"), "'bonds.tensile_strength'"));
  EXPECT_TRUE(has(set_error("bonds.shear_strength=1e300"), "'bonds.shear_strength'"));
  // The probe's strain must be small: 1e10 gave C11 = -8.5e18 GPa.
  const std::string strain = set_error("elastic.strain=1e10");
  EXPECT_TRUE(has(strain, "--set elastic.strain=1e10")) << strain;
  EXPECT_TRUE(has(strain, "'elastic.strain'")) << strain;
  EXPECT_NO_THROW(default_config({"elastic.strain=1e-2"}));
  // Densities and grip speeds beyond any solid ended as numerical failures (exit 3, non-finite
  // positions at step 50) instead of input errors.
  for (const char* assignment : {"material.density=1e300", "material.density=1e-300", "loading.velocity=1e300"})
    EXPECT_TRUE(has(set_error(assignment), "out of range")) << assignment;
}

}  // namespace
}  // namespace demcp
