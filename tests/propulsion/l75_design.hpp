#pragma once
// An L75-class LOX/ethanol gas-generator upper stage (VLS-Alfa's): the design problem's base
// (include/lvtraj/design/l75.hpp).
#include "lvtraj/design/l75.hpp"

namespace lvtraj_test {

inline lvtraj::vehicle::liquid_stage_design<lvtraj::propulsion::gas_generator> l75_stage() { return lvtraj::design::l75_stage(); }

}  // namespace lvtraj_test
