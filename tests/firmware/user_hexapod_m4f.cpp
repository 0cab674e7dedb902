// Firmware - every function of a user-generated solver for a plain 6-DOF hexapod (no turntable; the 6-3
// hinge layout of tests/crosscheck/mechanisms/hexapod_6_3.json) instantiated for float, for the
// Cortex-M4F cross-build check (check_cortex_m4f.cmake). C++14, compiled by arm-none-eabi-g++ only.
#include "hexapod_solver.hpp"

namespace flightsim {
namespace gen_hexapod {

#include "kinematic_instantiations.inc"
template Vec<float, 6> inverse_dynamics<float>(const Vec<float, 6>& q, const Vec<float, 6>& qd,
                                               const Vec<float, 6>& qdd) noexcept;
template Eigen::Matrix<float, 6, 6> mass_matrix<float>(const Vec<float, 6>& q) noexcept;
template Vec<float, 6> forward_dynamics<float>(const Vec<float, 6>& q, const Vec<float, 6>& qd,
                                               const Vec<float, 6>& F) noexcept;
template Vec<float, 6> bias_forces<float>(const Vec<float, 6>& q, const Vec<float, 6>& qd) noexcept;
template Vec<float, 1> energy<float>(const Vec<float, 6>& q, const Vec<float, 6>& qd) noexcept;

}  // namespace gen_hexapod
}  // namespace flightsim
