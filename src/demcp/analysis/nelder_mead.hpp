// SPDX-License-Identifier: MIT
// Nelder–Mead simplex minimisation (J. A. Nelder and R. Mead, The Computer Journal 7 (1965) 308):
// derivative-free, for a few unknowns and a function that is cheap next to its derivatives' cost.
#pragma once
#include <algorithm>
#include <array>
#include <numeric>

#include <Eigen/Core>

namespace demcp {

// Minimises f over R^N from the simplex {start, start + step e_k}: reflection 1, expansion 2,
// contraction ½ and shrink ½ toward the best vertex, for a fixed number of iterations (a fixed cost
// and a result that depends on nothing else). Returns the best vertex. Bounds are the caller's: f
// can clamp its argument and add a penalty for the distance clamped.
template <int N, class F>
Eigen::Matrix<double, N, 1> nelder_mead(const F& f, const Eigen::Matrix<double, N, 1>& start, double step,
                                        int iterations) {
  using Vec = Eigen::Matrix<double, N, 1>;
  std::array<Vec, N + 1> p;
  std::array<double, N + 1> v;
  for (int k = 0; k <= N; ++k) {
    p[k] = k == 0 ? start : Vec(start + step * Vec::Unit(k - 1));
    v[k] = f(p[k]);
  }
  std::array<int, N + 1> o;
  for (int it = 0; it < iterations; ++it) {
    std::iota(o.begin(), o.end(), 0);
    std::sort(o.begin(), o.end(), [&](int a, int b) { return v[a] < v[b]; });
    const int best = o[0], next_worst = o[N - 1], worst = o[N];
    Vec centroid = p[best];
    for (int k = 1; k < N; ++k) centroid += p[o[k]];
    centroid /= static_cast<double>(N);
    const Vec reflected = centroid + (centroid - p[worst]);
    const double fr = f(reflected);
    if (fr < v[best]) {
      const Vec expanded = centroid + 2.0 * (centroid - p[worst]);
      const double fe = f(expanded);
      if (fe < fr) {
        p[worst] = expanded, v[worst] = fe;
      } else {
        p[worst] = reflected, v[worst] = fr;
      }
    } else if (fr < v[next_worst]) {
      p[worst] = reflected, v[worst] = fr;
    } else {
      const Vec contracted = centroid + 0.5 * (p[worst] - centroid);
      const double fc = f(contracted);
      if (fc < v[worst]) {
        p[worst] = contracted, v[worst] = fc;
      } else {
        for (int k = 1; k <= N; ++k) {
          p[o[k]] = 0.5 * (p[o[k]] + p[best]);
          v[o[k]] = f(p[o[k]]);
        }
      }
    }
  }
  return p[static_cast<std::size_t>(std::min_element(v.begin(), v.end()) - v.begin())];
}

}  // namespace demcp
