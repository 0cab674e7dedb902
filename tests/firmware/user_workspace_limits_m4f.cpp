// Firmware - a user-generated kinematics-only solver of the default machine whose parameter file states
// every workspace limit (tests/crosscheck/workspace_limits.json), instantiated for float: the cost of the
// full workspace_margin (joint angles, leg clearances, condition number) on the Cortex-M4F. C++14,
// compiled by arm-none-eabi-g++ only.
#include "workspace_limits_solver.hpp"

namespace flightsim {
namespace gen_workspace_limits {

#include "kinematic_instantiations.inc"

}  // namespace gen_workspace_limits
}  // namespace flightsim
