// SPDX-License-Identifier: MIT
// Reading YAML and --set: defaults filled in, every error names file:line:column and key, the
// resolved YAML loads back to the same Config, and base: files are inherited.
#include <gtest/gtest.h>
#include <unistd.h>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>

#include "demcp/config/config.hpp"
#include "demcp/util/error.hpp"
#include "config_files.hpp"

namespace demcp {
namespace {

namespace fs = std::filesystem;

using test::ConfigFiles;
using test::input_error;

// The message names the file at line:column and the key, as the promise of exit code 2 requires.
void expect_points_at(const std::string& message, const std::string& file, int line, int column,
                      const std::string& key) {
  EXPECT_NE(message.find(file + ":" + std::to_string(line) + ":" + std::to_string(column) + ":"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("'" + key + "'"), std::string::npos) << message;
}

std::string load_error(const std::string& path) {
  return input_error([&] { load_config(path, {}); });
}

TEST_F(ConfigFiles, DefaultsAreFilledIn) {
  const Config config = load_config(write("c.yaml", "bonds:\n  modulus: 1e11\n"), {});
  EXPECT_EQ(config.get_real("bonds.modulus"), 1e11);
  EXPECT_TRUE(config.is_set_by_user("bonds.modulus"));
  // The brief's defaults, not read back from the table.
  EXPECT_EQ(config.get_string("name"), "default");
  EXPECT_EQ(config.get_int("seed"), 1);
  EXPECT_EQ(config.get_string("packing.type"), "random");
  EXPECT_EQ(config.get_real("packing.porosity"), 0.36);
  EXPECT_EQ(config.get_real_list("packing.lattice_cells"), (std::vector<double>{4, 4, 4}));
  EXPECT_EQ(config.get_real_list("specimen.size"), (std::vector<double>{4e-3, 4e-3, 8e-3}));
  EXPECT_TRUE(config.get_bool("bonds.reform"));
  EXPECT_FALSE(config.get_bool("bonds.rewiring"));
  EXPECT_EQ(config.get_string("anisotropy.normal.axes"), "100");
  EXPECT_EQ(config.get_int("elastic.max_iterations"), 20000);
  EXPECT_FALSE(config.is_set_by_user("seed"));
  EXPECT_EQ(config.origin("seed").where(), "default");
}

// The location travels with the error as data too (the Python module's ConfigError attributes),
// and agrees with the message.
TEST_F(ConfigFiles, ErrorCarriesTheLocationItNames) {
  const std::string path = write("c.yaml", "bonds:\n  modulus: -3\n");
  try {
    load_config(path, {});
    FAIL() << "a negative modulus was accepted";
  } catch (const InputError& e) {
    expect_points_at(e.what(), path, 2, 3, "bonds.modulus");
    EXPECT_EQ(e.location().key, "bonds.modulus");
    EXPECT_EQ(e.location().source, path);
    EXPECT_EQ(e.location().line, 2);
    EXPECT_EQ(e.location().column, 3);
  }
  try {
    default_config({"loading.velocity=fast"});
    FAIL() << "a word was accepted as a velocity";
  } catch (const InputError& e) {
    EXPECT_EQ(e.location().key, "loading.velocity");
    EXPECT_EQ(e.location().source, "--set loading.velocity=fast");
    EXPECT_EQ(e.location().line, 0);
  }
  try {
    load_config(write("s.yaml", "bonds: [1,\n"), {});
    FAIL() << "broken YAML was accepted";
  } catch (const InputError& e) {
    EXPECT_TRUE(e.location().key.empty());
    EXPECT_GT(e.location().line, 0);
  }
}

TEST_F(ConfigFiles, EmptyFileGivesTheDefaults) {
  const Config config = load_config(write("c.yaml", "# nothing set\n"), {});
  EXPECT_EQ(config_hash(config), config_hash(default_config({})));
}

TEST_F(ConfigFiles, DottedKeysAndNestedSectionsAreEquivalent) {
  const Config nested = load_config(write("a.yaml", "anisotropy:\n  normal:\n    beta: 1.5\n"), {});
  const Config dotted = load_config(write("b.yaml", "anisotropy.normal.beta: 1.5\n"), {});
  EXPECT_EQ(nested.get_real("anisotropy.normal.beta"), 1.5);
  EXPECT_EQ(config_hash(nested), config_hash(dotted));
}

TEST_F(ConfigFiles, NumbersFollowTheirType) {
  const Config config = load_config(
      write("c.yaml", "seed: 42\nbonds:\n  modulus: 200000000000\n  tensile_strength: 1e9\n"), {});
  EXPECT_EQ(config.get_int("seed"), 42);
  EXPECT_EQ(config.get_real("bonds.modulus"), 2e11);
  EXPECT_EQ(config.get_real("bonds.tensile_strength"), 1e9);
  expect_points_at(load_error(write("i.yaml", "name: x\nseed: 1.5\n")), "i.yaml", 2, 1, "seed");
  expect_points_at(load_error(write("b.yaml", "output:\n  vtk: yes\n")), "b.yaml", 2, 3,
                   "output.vtk");
  expect_points_at(load_error(write("r.yaml", "bonds:\n  modulus: stiff\n")), "r.yaml", 2, 3,
                   "bonds.modulus");
}

TEST_F(ConfigFiles, YamlSyntaxErrorGivesTheParserPosition) {
  // The indented "name:" cannot start a value of "seed": yaml-cpp stops at its ':' (line 2, col 7).
  const std::string message = load_error(write("s.yaml", "seed: 3\n  name: x\n"));
  EXPECT_NE(message.find("s.yaml:2:7:"), std::string::npos) << message;
}

TEST_F(ConfigFiles, UnknownKeySuggestsTheClosest) {
  const std::string message =
      load_error(write("u.yaml", "seed: 2\nbonds:\n  modulus: 1e9\n  modulis: 1e9\n"));
  expect_points_at(message, "u.yaml", 4, 3, "bonds.modulis");
  EXPECT_NE(message.find("'bonds.modulus'"), std::string::npos) << message;

  const std::string section = load_error(write("g.yaml", "bond:\n  modulus: 1e9\n"));
  expect_points_at(section, "g.yaml", 1, 1, "bond");
  EXPECT_NE(section.find("'bonds'"), std::string::npos) << section;
}

TEST_F(ConfigFiles, WrongNodeKindIsATypeError) {
  expect_points_at(load_error(write("m.yaml", "seed:\n  a: 1\n")), "m.yaml", 1, 1, "seed");
  expect_points_at(load_error(write("s.yaml", "loading:\n  velocity: [1, 2]\n")), "s.yaml", 2, 3,
                   "loading.velocity");
  expect_points_at(load_error(write("g.yaml", "seed: 1\nbonds: 5\n")), "g.yaml", 2, 1, "bonds");
  expect_points_at(load_error(write("l.yaml", "specimen:\n  size: 4e-3\n")), "l.yaml", 2, 3,
                   "specimen.size");
  expect_points_at(load_error(write("n.yaml", "bonds:\n  modulus:\n")), "n.yaml", 2, 3,
                   "bonds.modulus");
}

TEST_F(ConfigFiles, OutOfRangeNamesTheRangeAndUnit) {
  const std::string porosity = load_error(write("p.yaml", "packing:\n  porosity: 0.7\n"));
  expect_points_at(porosity, "p.yaml", 2, 3, "packing.porosity");
  EXPECT_NE(porosity.find("[0.25, 0.6]"), std::string::npos) << porosity;

  const std::string modulus = load_error(write("m.yaml", "bonds:\n    modulus: -1\n"));
  expect_points_at(modulus, "m.yaml", 2, 5, "bonds.modulus");
  EXPECT_NE(modulus.find("Pa"), std::string::npos) << modulus;
  EXPECT_NE(modulus.find("> 0"), std::string::npos) << modulus;

  // Open and closed ends: λ̄ in (0, 1], local damping in [0, 1).
  EXPECT_FALSE(load_error(write("r0.yaml", "bonds:\n  radius_multiplier: 0\n")).empty());
  EXPECT_EQ(load_config(write("r1.yaml", "bonds:\n  radius_multiplier: 1\n"), {})
                .get_real("bonds.radius_multiplier"),
            1.0);
  EXPECT_EQ(load_config(write("d0.yaml", "dynamics:\n  damping: 0\n"), {})
                .get_real("dynamics.damping"),
            0.0);
  expect_points_at(load_error(write("d1.yaml", "dynamics:\n  damping: 1\n")), "d1.yaml", 2, 3,
                   "dynamics.damping");
  expect_points_at(load_error(write("i.yaml", "output:\n  record_every: 0\n")), "i.yaml", 2, 3,
                   "output.record_every");
}

TEST_F(ConfigFiles, ChoiceErrorListsTheChoices) {
  const std::string message = load_error(write("c.yaml", "seed: 1\npacking:\n  type: hexagonal\n"));
  expect_points_at(message, "c.yaml", 3, 3, "packing.type");
  for (const char* choice : {"random", "sc", "fcc", "bcc", "file"}) {
    EXPECT_NE(message.find(choice), std::string::npos) << message;
  }
}

TEST_F(ConfigFiles, ListsCheckLengthAndEveryElement) {
  const Config config = load_config(write("ok.yaml", "packing:\n  lattice_cells: [8, 6, 4]\n"), {});
  EXPECT_EQ(config.get_real_list("packing.lattice_cells"), (std::vector<double>{8, 6, 4}));
  expect_points_at(load_error(write("n.yaml", "specimen:\n  size: [1e-3, 2e-3]\n")), "n.yaml", 2, 3,
                   "specimen.size");
  const std::string element =
      load_error(write("e.yaml", "specimen:\n  size: [1e-3, -2e-3, 1e-3]\n"));
  expect_points_at(element, "e.yaml", 2, 3, "specimen.size");
  EXPECT_NE(element.find("element 2"), std::string::npos) << element;
  expect_points_at(load_error(write("t.yaml", "specimen:\n  size:\n    - 1e-3\n    - x\n    - 1\n")),
                   "t.yaml", 2, 3, "specimen.size");
}

TEST_F(ConfigFiles, WrittenUnitsAreCheckedNotConverted) {
  const Config config =
      load_config(write("ok.yaml", "specimen:\n  gauge_diameter: 6e-3 m\n  size: [1 m, 2, 3 m]\n"),
                  {});
  EXPECT_EQ(config.get_real("specimen.gauge_diameter"), 6e-3);
  EXPECT_EQ(config.get_real_list("specimen.size"), (std::vector<double>{1, 2, 3}));
  const std::string message = load_error(write("mm.yaml", "specimen:\n  gauge_diameter: 6 mm\n"));
  expect_points_at(message, "mm.yaml", 2, 3, "specimen.gauge_diameter");
  expect_points_at(load_error(write("d.yaml", "packing:\n  porosity: 0.3 m\n")), "d.yaml", 2, 3,
                   "packing.porosity");
}

TEST_F(ConfigFiles, KeySetTwiceIsAnError) {
  expect_points_at(load_error(write("t.yaml", "seed: 1\nbonds:\n  modulus: 1e9\nbonds.modulus: 2e9\n")),
                   "t.yaml", 4, 1, "bonds.modulus");
}

TEST_F(ConfigFiles, MissingFileIsNamed) {
  const std::string message = load_error((dir_ / "absent.yaml").string());
  EXPECT_NE(message.find("cannot open '"), std::string::npos) << message;
  EXPECT_NE(message.find("absent.yaml"), std::string::npos) << message;
}

TEST_F(ConfigFiles, TopLevelMustBeAMap) {
  const std::string message = load_error(write("l.yaml", "- seed\n- name\n"));
  EXPECT_NE(message.find("l.yaml:1:1:"), std::string::npos) << message;
}

TEST_F(ConfigFiles, OverridesApplyAfterTheFile) {
  const std::string path = write("c.yaml", "loading:\n  velocity: 1.0\nseed: 3\n");
  const Config config = load_config(
      path, {"loading.velocity=0.05", "packing.lattice_cells=[8,8,2]", "name=run: a#1"});
  EXPECT_EQ(config.get_real("loading.velocity"), 0.05);
  EXPECT_EQ(config.get_int("seed"), 3);
  EXPECT_EQ(config.get_real_list("packing.lattice_cells"), (std::vector<double>{8, 8, 2}));
  EXPECT_EQ(config.get_string("name"), "run: a#1");
  EXPECT_EQ(config.origin("loading.velocity").where(), "--set loading.velocity=0.05");
  EXPECT_EQ(config.origin("seed").where(), path + ":3:1");
}

TEST(ConfigOverrides, ErrorsNameTheArgument) {
  const auto set_error = [](const std::string& assignment) {
    return input_error([&] { default_config({assignment}); });
  };
  const std::string type = set_error("bonds.modulus=abc");
  EXPECT_EQ(type.rfind("--set bonds.modulus=abc: ", 0), 0u) << type;
  EXPECT_NE(type.find("'bonds.modulus'"), std::string::npos) << type;

  const std::string unknown = set_error("loading.velocty=1");
  EXPECT_EQ(unknown.rfind("--set loading.velocty=1: ", 0), 0u) << unknown;
  EXPECT_NE(unknown.find("'loading.velocity'"), std::string::npos) << unknown;

  EXPECT_EQ(set_error("seed").rfind("--set seed: ", 0), 0u);
  EXPECT_NE(set_error("packing.porosity=0.1").find("[0.25, 0.6]"), std::string::npos);
  EXPECT_NE(set_error("specimen.size=[1,2]").find("'specimen.size'"), std::string::npos);
  EXPECT_NE(set_error("specimen.size=[1,2").find("'specimen.size'"), std::string::npos);
  EXPECT_NE(set_error("bonds.reform=1").find("'bonds.reform'"), std::string::npos);
  EXPECT_EQ(default_config({"bonds.reform=false"}).get_bool("bonds.reform"), false);
}

TEST(ConfigGetters, WrongTypeIsAProgrammingError) {
  const Config config;
  EXPECT_THROW(config.get_real("seed"), std::logic_error);
  EXPECT_THROW(config.get_int("no.such.key"), std::logic_error);
  EXPECT_EQ(config.get_string("packing.type"), "random");  // choices read as strings
}

TEST_F(ConfigFiles, RequirePointsAtTheKeysSource) {
  const Config config =
      load_config(write("c.yaml", "seed: 1\nspecimen:\n  gauge_length: 1e-3\n"), {});
  const std::string message = input_error([&] {
    config.require(config.get_real("specimen.gauge_length") > 2e-3, "specimen.gauge_length",
                   "must exceed the element diameter");
  });
  expect_points_at(message, "c.yaml", 3, 3, "specimen.gauge_length");
  EXPECT_NE(message.find("element diameter"), std::string::npos) << message;
  EXPECT_NO_THROW(config.require(true, "specimen.gauge_length", "unused"));
  const std::string by_default =
      input_error([&] { config.require(false, "bonds.modulus", "too soft"); });
  EXPECT_NE(by_default.find("'bonds.modulus'"), std::string::npos) << by_default;
  EXPECT_NE(by_default.find("default"), std::string::npos) << by_default;
}

// Every key of `a` and `b` holds the same value, compared by type.
void expect_same_values(const Config& a, const Config& b) {
  for (const ParamSpec& spec : parameter_table()) {
    switch (spec.type) {
      case ParamType::boolean: EXPECT_EQ(a.get_bool(spec.key), b.get_bool(spec.key)); break;
      case ParamType::integer: EXPECT_EQ(a.get_int(spec.key), b.get_int(spec.key)); break;
      case ParamType::real: EXPECT_EQ(a.get_real(spec.key), b.get_real(spec.key)) << spec.key; break;
      case ParamType::string:
      case ParamType::choice: EXPECT_EQ(a.get_string(spec.key), b.get_string(spec.key)); break;
      case ParamType::real_list:
        EXPECT_EQ(a.get_real_list(spec.key), b.get_real_list(spec.key)) << spec.key;
        break;
    }
  }
}

TEST_F(ConfigFiles, ResolvedYamlLoadsBackToTheSameConfig) {
  Config original = default_config({"seed=123456789012", "anisotropy.shear.axes=111",
                                    "hardening.scheme=next_nearest", "output.vtk=false"});
  const Origin here{"test"};
  // Reals that have no short decimal form must survive the text round trip bit for bit.
  original.set("bonds.modulus", "2.0000000000000004e11", here);
  original.set("packing.porosity", "0.33333333333333331", here);  // 1/3 to 17 digits
  original.set("dynamics.timestep", "2.5e-300", here);
  original.set("specimen.size", "[1e-3, 0.30000000000000004, 7]", here);
  original.set("name", "quote \" back\\slash: colon # hash\ttab", here);
  original.set("packing.file", "", here);

  const std::string path = write("resolved.yaml", to_yaml(original));
  const Config reloaded = load_config(path, {});
  expect_same_values(original, reloaded);
  EXPECT_EQ(config_hash(original), config_hash(reloaded));
  for (const ParamSpec& spec : parameter_table()) {
    EXPECT_TRUE(reloaded.is_set_by_user(spec.key)) << spec.key << " missing from to_yaml";
  }
}

TEST(ConfigHash, ChangesWithAnyValueEvenByOneUlp) {
  const Config base = default_config({});
  Config nudged = base;
  char next_up[32];
  const auto end = std::to_chars(next_up, next_up + sizeof next_up, std::nextafter(2e11, 3e11)).ptr;
  nudged.set("bonds.modulus", std::string(next_up, end), Origin{"test"});
  ASSERT_NE(nudged.get_real("bonds.modulus"), base.get_real("bonds.modulus"));
  EXPECT_NE(config_hash(base), config_hash(nudged));
  EXPECT_NE(config_hash(base), config_hash(default_config({"output.plot=false"})));
  // Where a value came from does not matter, only the value.
  EXPECT_EQ(config_hash(base), config_hash(default_config({"seed=1"})));
}

TEST_F(ConfigFiles, BaseFileIsInheritedAndOverridden) {
  write("common/base.yaml", "seed: 7\nbonds:\n  modulus: 1e11\n  tensile_strength: 2e9\n");
  const std::string child =
      write("runs/child.yaml", "base: ../common/base.yaml\nbonds:\n  tensile_strength: 3e9\n");
  const Config config = load_config(child, {"seed=9"});
  EXPECT_EQ(config.get_real("bonds.modulus"), 1e11);
  EXPECT_EQ(config.get_real("bonds.tensile_strength"), 3e9);
  EXPECT_EQ(config.get_int("seed"), 9);
  EXPECT_NE(config.origin("bonds.modulus").where().find("base.yaml:3:3"), std::string::npos);
  // An error inside the base file names the base file.
  write("common/bad.yaml", "seed: 1\nseeed: 2\n");
  const std::string bad = write("runs/uses_bad.yaml", "base: ../common/bad.yaml\n");
  expect_points_at(load_error(bad), "bad.yaml", 2, 1, "seeed");
}

TEST_F(ConfigFiles, BaseErrors) {
  const std::string missing = write("m.yaml", "seed: 1\nbase: nowhere.yaml\n");
  const std::string message = load_error(missing);
  expect_points_at(message, "m.yaml", 2, 1, "base");
  EXPECT_NE(message.find("nowhere.yaml"), std::string::npos) << message;

  write("a.yaml", "base: b.yaml\n");
  const std::string b = write("b.yaml", "base: a.yaml\n");
  EXPECT_NE(load_error(b).find("'base'"), std::string::npos);
}

}  // namespace
}  // namespace demcp
