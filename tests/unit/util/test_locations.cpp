// SPDX-License-Identifier: MIT
// The one lookup of the program's scripts and data, and the check of the Python interpreter.
#include "demcp/util/locations.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "demcp/util/error.hpp"

namespace fs = std::filesystem;
using demcp::python_plot_problem;
using demcp::Resource;
using demcp::resource_dir;

namespace {

// A new folder for one test; the variable it sets is removed again at the end.
struct EnvFolder {
  fs::path dir;
  const char* variable;
  EnvFolder(const std::string& tag, const char* var) : variable(var) {
    dir = fs::temp_directory_path() / ("demcp_locations_" + tag + "_" + std::to_string(getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    setenv(variable, dir.c_str(), 1);
  }
  ~EnvFolder() {
    unsetenv(variable);
    fs::remove_all(dir);
  }
};

}  // namespace

TEST(ResourceDir, AFolderInTheEnvironmentHoldingTheFileComesFirst) {
  EnvFolder data("data", "DEMCP_DATA_DIR");
  std::ofstream(data.dir / "cubic_elastic_constants.csv") << "id\n";
  EXPECT_EQ(resource_dir(Resource::data), fs::canonical(data.dir));
}

TEST(ResourceDir, WithoutItTheTestBinaryFindsTheSourceTree) {
  // The test binary lies in the build folder, with no share/demcp beside it: the source tree's.
  EnvFolder empty("empty", "DEMCP_SCRIPTS_DIR");  // holds no plot_stress_strain.py: passed over
  const fs::path scripts = resource_dir(Resource::scripts);
  EXPECT_TRUE(fs::is_regular_file(scripts / "plot_stress_strain.py")) << scripts;
  EXPECT_NE(scripts, fs::canonical(empty.dir));
  EXPECT_TRUE(fs::is_regular_file(resource_dir(Resource::data) / "cubic_elastic_constants.csv"));
}

TEST(PythonPlotProblem, AnInterpreterThatDoesNotRunIsNamedAsSuch) {
  for (const std::string python : {"/nonexistent/python3", "/bin/false"}) {
    const std::string why = python_plot_problem(python);
    EXPECT_NE(why.find("the Python interpreter " + python + " does not run"), std::string::npos) << why;
    EXPECT_NE(why.find("DEMCP_PYTHON"), std::string::npos) << why;
  }
  EXPECT_NE(python_plot_problem("").find("no Python interpreter"), std::string::npos);
}
