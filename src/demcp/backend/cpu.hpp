// SPDX-License-Identifier: MIT
// Helpers shared by the CPU back-end's files (backend.hpp lists what the rest of the code calls).
#pragma once
#include "demcp/model/system.hpp"

namespace demcp::backend::cpu {

// Adds the many-body term's forces to each element's resultant (called by gather_forces).
void gather_manybody_forces(System& s);
// Adds the contact forces to each element's resultant (called by gather_forces).
void gather_contact_forces(System& s);

}  // namespace demcp::backend::cpu
