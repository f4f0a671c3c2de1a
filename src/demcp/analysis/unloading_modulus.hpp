// SPDX-License-Identifier: MIT
// The modulus of an unloading branch of a tensile curve (summary.json `unloading_moduli_Pa`).
#pragma once
#include <span>

namespace demcp {

// The slope of stress against strain over the upper 80 % of an unloading branch: the least-squares
// line (free intercept) through the samples from the branch's largest strain on (before it the grips
// were still pulling while they turned) whose stress is at least the last sample's plus 20 % of the
// drop from the largest-strain sample to the last. The lowest 20 % are left out: there the grips turn
// back and the reverse flow of a Bauschinger effect starts. Samples in time order; strain
// dimensionless, stress in Pa. NaN when fewer than 3 samples qualify or their strains do not vary.
// Throws std::invalid_argument when strain and stress differ in length.
double unloading_modulus(std::span<const double> strain, std::span<const double> stress);

}  // namespace demcp
