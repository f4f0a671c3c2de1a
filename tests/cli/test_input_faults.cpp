// SPDX-License-Identifier: MIT
// Input at fault, met where the program used to end with an internal error (exit 1), hang, or accept
// it: each is exit 2 with a message naming the key, file and line, or the path and the system's reason.
// Sizes beyond the machine, cells too small for the pair search, devices and folders where files are
// expected, disks that refuse a write, damaged run folders on resume, values outside physics.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "../support/cli.hpp"

namespace fs = std::filesystem;

namespace {

using demcp::test::Result;

// Every run is bounded in time: a case that hung (reading /dev/zero) fails instead. (No ulimit -v:
// the sanitizer builds reserve terabytes of address space.)
Result run(const std::string& args) {
  const char* exe = std::getenv("DEMCP_BINARY") ? std::getenv("DEMCP_BINARY") : DEMCP_TEST_BINARY;
  return demcp::test::run_shell("timeout 60 " + std::string(exe) + " " + args);
}

fs::path scratch(const std::string& name) { return demcp::test::scratch_dir("faults_" + name); }

fs::path write(const fs::path& dir, const std::string& name, const std::string& text) {
  return demcp::test::write_text(dir, name, text);
}

bool has(const Result& r, const std::string& part) { return r.output.find(part) != std::string::npos; }

// A small cylinder (about 300 elements, a second a run) that fractures nothing in 100 steps.
const std::string kSmall =
    "--set specimen.shape=cylinder --set specimen.gauge_diameter=2e-3 --set specimen.gauge_length=4e-3 "
    "--set output.plot=false --quiet ";

}  // namespace

TEST(InputFaults, PeriodicCellTooSmallForThePairSearchNamesTheKey) {
  const fs::path d = scratch("cell");
  Result r = run("elastic --set 'specimen.size=[5e-4,5e-4,5e-4]' --out " + (d / "a").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "'specimen.size'") && has(r, "pair search")) << r.output;
  r = run("elastic --set elastic.cell_elements=10 --out " + (d / "b").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "'elastic.cell_elements'") && has(r, "at least")) << r.output;
  r = run("elastic --set packing.type=fcc --set 'packing.lattice_cells=[1,1,1]' --out " + (d / "c").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "'packing.lattice_cells'")) << r.output;
  // An open specimen smaller than the packing's own pair search: its packing box is made wide enough,
  // and what is left of the specimen is judged (here: no elements in it).
  r = run("run --set specimen.shape=box --set 'specimen.size=[3e-4,3e-4,3e-4]' --quiet --out " + (d / "e").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "no elements")) << r.output;
}

TEST(InputFaults, RequestsBeyondTheMachinesMemoryAreRefusedWithTheEstimate) {
  const fs::path d = scratch("memory");
  // 1 m³ of 0.2 mm spheres: 1.8e10 elements.
  Result r = run("run --set specimen.shape=box --set 'specimen.size=[1,1,1]' --quiet --out " + (d / "a").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "GiB") && has(r, "available") && has(r, "'specimen.*'")) << r.output;
  EXPECT_FALSE(fs::exists(d / "a" / "config.yaml"));
  r = run("elastic --set elastic.cell_elements=1000000000 --out " + (d / "b").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "'elastic.cell_elements'") && has(r, "GiB")) << r.output;
  r = run("bench --elements 1000000000");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "--elements") && has(r, "GiB")) << r.output;
}

TEST(InputFaults, DevicesAndFoldersWhereAFileIsExpected) {
  const fs::path d = scratch("devices");
  fs::create_directories(d / "folder");
  Result r = run("run " + write(d, "zero.yaml", "base: /dev/zero\n").string() + " --out " + (d / "a").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "zero.yaml:1:1") && has(r, "not a regular file")) << r.output;
  r = run("run " + write(d, "dir.yaml", "base: folder\n").string() + " --out " + (d / "b").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "dir.yaml:1:1") && has(r, "folder")) << r.output;
  r = run("run " + kSmall + "--set packing.type=file --set packing.file=/dev/zero --out " + (d / "c").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "'packing.file'") && has(r, "not a regular file")) << r.output;
  r = run("run " + kSmall + "--set output.reference_curve=/dev/zero --out " + (d / "d").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "'output.reference_curve'")) << r.output;
  r = run("fields /dev/zero /dev/zero --out " + (d / "f.vtu").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "not a regular file")) << r.output;
  r = run("run " + write(d, "two.yaml", "name: a\n---\nname: b\n").string() + " --out " + (d / "e").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "two.yaml:2:1")) << r.output;
}

TEST(InputFaults, OutputThatCannotBeWrittenNamesThePathAndTheReason) {
  const fs::path d = scratch("write");
  const fs::path file = write(d, "plain", "x");
  // A folder under a regular file cannot be made (root ignores permissions, not this).
  Result r = run("run " + kSmall + "--max-steps 10 --out " + (file / "out").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, (file / "out").string()) && has(r, "Not a directory")) << r.output;
  r = run("run " + kSmall + "--max-steps 10 --out /dev/full");
  EXPECT_EQ(r.code, 2) << r.output;
  // A disk that refuses the writes: a 16 kB file-size limit (SIGXFSZ ignored, so write(2) fails with
  // EFBIG, as it fails with ENOSPC on a full disk); the frames are the first files above it.
  const char* exe = std::getenv("DEMCP_BINARY") ? std::getenv("DEMCP_BINARY") : DEMCP_TEST_BINARY;
  r = demcp::test::run_shell("trap '' XFSZ; ulimit -f 16; timeout 60 " + std::string(exe) + " run " + kSmall +
                             "--max-steps 10 --out " + (d / "full").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "File too large") && has(r, (d / "full").string())) << r.output;
}

TEST(InputFaults, DamagedRunFolderOnResumeNamesTheFile) {
  const fs::path d = scratch("resume");
  const Result first = run("run " + kSmall + "--max-steps 100 --checkpoint-every 100 --set output.record_every=20 --out " +
                           (d / "run").string());
  ASSERT_EQ(first.code, 0) << first.output;
  const auto damaged = [&](const std::string& name, auto&& damage) {
    const fs::path copy = d / name;
    fs::copy(d / "run", copy, fs::copy_options::recursive);
    damage(copy);
    return run("run --resume " + copy.string() + " --quiet --max-steps 120");
  };
  Result r = damaged("no_csv", [](const fs::path& p) { fs::remove(p / "stress_strain.csv"); });
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "stress_strain.csv")) << r.output;
  r = damaged("bad_row", [](const fs::path& p) {
    std::ifstream in(p / "stress_strain.csv");
    std::string header, row;
    std::getline(in, header);
    std::getline(in, row);
    in.close();
    std::ofstream(p / "stress_strain.csv") << header << "\n" << row << "\n" << "40,0,0,0,abc,1,0,0,0,0,0,0,0,0\n";
  });
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "stress_strain.csv") && has(r, "line 3") && has(r, "'abc'")) << r.output;
  r = damaged("bad_pvd", [](const fs::path& p) { std::ofstream(p / "vtk" / "series.pvd") << "<?xml version=\"1.0\"?>\n"; });
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "series.pvd")) << r.output;
}

TEST(InputFaults, ValuesOutsidePhysicsAreRefusedBeforeAnyWork) {
  const fs::path d = scratch("values");
  // Strengths overflowed at the first reformation and the run ended with an internal error.
  Result r = run("run " + kSmall + "--set hardening.scheme=self --set hardening.self_increment=1e300 --out " +
                 (d / "a").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "'hardening.self_increment'")) << r.output;
  EXPECT_FALSE(fs::exists(d / "a"));
  // A count past 2^31 became one grain; more grains than elements is no polycrystal either.
  r = run("run " + kSmall + "--set grains.count=2147483649 --out " + (d / "b").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "'grains.count'")) << r.output;
  r = run("run " + kSmall + "--set grains.count=100000 --out " + (d / "c").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "'grains.count'") && has(r, "one grain per element")) << r.output;
  r = run("elastic --set elastic.strain=1e10 --out " + (d / "e").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "'elastic.strain'")) << r.output;
  // The probe shears its cell, which the contact search cannot handle: it ended the process.
  r = run("elastic --set contact.enabled=true --out " + (d / "f").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "'contact.enabled'")) << r.output;
}

TEST(InputFaults, FitTargetsMustBeFiniteStableCrystals) {
  const fs::path d = scratch("fit");
  for (const char* target : {"--C11 1e300 --C12 1e299 --C44 1e299", "--C11 inf --C12 100 --C44 100",
                             "--C11 nan --C12 100 --C44 100"}) {
    const Result r = run(std::string("fit ") + target + " --out " + (d / "a").string());
    EXPECT_EQ(r.code, 2) << target << ": " << r.output;
    EXPECT_TRUE(has(r, "fit target")) << r.output;
  }
  // C11 + 2 C12 < 0: the bulk modulus is negative, whatever the pair model reaches.
  const Result born = run("fit --C11 100 --C12 -60 --C44 50 --out " + (d / "b").string());
  EXPECT_EQ(born.code, 2) << born.output;
  EXPECT_TRUE(has(born, "not a stable cubic crystal") && has(born, "C11 + 2 C12 = -20")) << born.output;
  EXPECT_FALSE(fs::exists(d / "a"));
  EXPECT_FALSE(fs::exists(d / "b"));
}

TEST(InputFaults, PackingFileLinesThatAreNotSpheres) {
  const fs::path d = scratch("packing");
  std::ostringstream text;
  for (int k = 0; k < 20; ++k) text << 2e-4 * k << " 0 0 1e-4\n";
  const std::string good = text.str();
  Result r = run("run " + kSmall + "--set packing.type=file --set packing.file=" +
                 write(d, "nan.txt", good + "nan 0 0 1e-4\n").string() + " --out " + (d / "a").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "nan.txt:21:") && has(r, "not a finite number")) << r.output;
  r = run("run " + kSmall + "--set packing.type=file --set packing.file=" +
          write(d, "dup.txt", good + "4e-4 0 0 1e-4\n").string() + " --out " + (d / "b").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "dup.txt:21:") && has(r, "line 3")) << r.output;
}

TEST(InputFaults, ElasticProbeWarnsWhenItsResponseIsNotLinear) {
  const fs::path d = scratch("nonlinear");
  // The default packing's second-order part is 0.235 h: 2.4e-3 at h = 1e-2, above the 1e-3 of the warning.
  Result r = run("elastic --set elastic.strain=1e-2 --set 'specimen.size=[2e-3,2e-3,2e-3]' --out " + (d / "a").string());
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(has(r, "warning: the probe's response is not linear")) << r.output;
  r = run("elastic --set 'specimen.size=[2e-3,2e-3,2e-3]' --out " + (d / "b").string());
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_FALSE(has(r, "not linear")) << r.output;
}
