// SPDX-License-Identifier: MIT
// Shared by the run-level physics tests: a run's stress-strain curve read back from its
// stress_strain.csv (columns found by name), and the mean stress over a strain window.
#pragma once
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace demcp::test {

struct Curve {
  std::vector<double> strain, stress;  // extensometer strain, stress (Pa)
};

inline Curve read_curve(const std::filesystem::path& out) {
  Curve c;
  std::ifstream csv(out / "stress_strain.csv");
  std::string line, cell;
  std::getline(csv, line);
  std::vector<std::string> header;
  for (std::stringstream h(line); std::getline(h, cell, ',');) header.push_back(cell);
  const auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  const std::size_t strain = column("strain"), stress = column("stress_Pa");
  while (std::getline(csv, line)) {
    std::vector<double> row;
    for (std::stringstream r(line); std::getline(r, cell, ',');) row.push_back(std::stod(cell));
    c.strain.push_back(row.at(strain));
    c.stress.push_back(row.at(stress));
  }
  return c;
}

// Mean stress over the records with strain in [lo, hi) (NaN if none).
inline double mean_stress(const Curve& c, double lo, double hi) {
  double sum = 0;
  int n = 0;
  for (std::size_t k = 0; k < c.strain.size(); ++k)
    if (c.strain[k] >= lo && c.strain[k] < hi) {
      sum += c.stress[k];
      ++n;
    }
  return n ? sum / n : NAN;
}

}  // namespace demcp::test
