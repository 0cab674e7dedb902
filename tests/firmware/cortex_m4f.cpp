// Firmware - every function of the baked default solver instantiated for float, so that the Cortex-M4F
// cross-build check (check_cortex_m4f.cmake) can measure and inspect one symbol per function.
//
// Explicit instantiation definitions rather than extern "C" wrappers: the size and stack table then
// shows the generated code itself, not wrapper copies, and the mangled names say which function is which.
// This file must stay C++14 (the generated headers' contract) and is compiled by arm-none-eabi-g++ only.
#include "flightsim/default_solver.hpp"

namespace flightsim {
namespace gen_default {

#include "kinematic_instantiations.inc"
template float gimbal_determinant<float>(const Vec<float, 9>& q) noexcept;
template void inverse_dynamics<float>(const Vec<float, 9>& q, const Vec<float, 9>& qd, const Vec<float, 9>& qdd,
                                      Vec<float, 6>& F, Vec<float, 3>& M) noexcept;
template Vec<float, 9> forward_dynamics<float>(const Vec<float, 9>& q, const Vec<float, 9>& qd, const Vec<float, 6>& F,
                                               const Vec<float, 3>& M) noexcept;
template Eigen::Matrix<float, 9, 9> mass_matrix<float>(const Vec<float, 9>& q) noexcept;
template Vec<float, 9> bias_forces<float>(const Vec<float, 9>& q, const Vec<float, 9>& qd) noexcept;
template Vec<float, 1> energy<float>(const Vec<float, 9>& q, const Vec<float, 9>& qd) noexcept;

}  // namespace gen_default
}  // namespace flightsim
