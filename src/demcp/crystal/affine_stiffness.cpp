// SPDX-License-Identifier: MIT
#include "demcp/crystal/affine_stiffness.hpp"

#include <array>
#include <stdexcept>

namespace demcp {

Mat6 affine_stiffness(std::span<const Vec3> directions, std::span<const double> kn, std::span<const double> ks,
                      std::span<const double> weights) {
  if (kn.size() != directions.size() || ks.size() != directions.size() || weights.size() != directions.size())
    throw std::invalid_argument("affine_stiffness: directions, kn, ks and weights differ in length");
  constexpr std::array<std::array<int, 2>, 6> pair{{{0, 0}, {1, 1}, {2, 2}, {1, 2}, {0, 2}, {0, 1}}};
  const auto delta = [](int a, int b) { return a == b ? 1.0 : 0.0; };
  Mat6 C = Mat6::Zero();
  for (std::size_t c = 0; c < directions.size(); ++c) {
    const Vec3& n = directions[c];
    const double central = weights[c] * (kn[c] - ks[c]);
    const double tangential = 0.25 * weights[c] * ks[c];
    for (int I = 0; I < 6; ++I) {
      const int i = pair[I][0], j = pair[I][1];
      for (int J = 0; J < 6; ++J) {
        const int k = pair[J][0], l = pair[J][1];
        C(I, J) += central * n[i] * n[j] * n[k] * n[l] +
                   tangential * (delta(i, k) * n[j] * n[l] + delta(i, l) * n[j] * n[k] + delta(j, k) * n[i] * n[l] +
                                 delta(j, l) * n[i] * n[k]);
      }
    }
  }
  return C;
}

}  // namespace demcp
