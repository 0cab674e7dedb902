// Firmware - every function of a user-generated solver for a one-ring machine (one_ring.json of
// tests/crosscheck/mechanisms: a cabin turning about a tilted axis, mass centre off it) instantiated for
// float, for the Cortex-M4F cross-build check (check_cortex_m4f.cmake). C++14, arm-none-eabi-g++ only.
#include "one_ring_solver.hpp"

namespace flightsim {
namespace gen_one_ring {

#include "kinematic_instantiations.inc"
template void inverse_dynamics<float>(const Vec<float, 7>& q, const Vec<float, 7>& qd, const Vec<float, 7>& qdd,
                                      Vec<float, 6>& F, Vec<float, 1>& M) noexcept;
template Eigen::Matrix<float, 7, 7> mass_matrix<float>(const Vec<float, 7>& q) noexcept;
template Vec<float, 7> forward_dynamics<float>(const Vec<float, 7>& q, const Vec<float, 7>& qd, const Vec<float, 6>& F,
                                               const Vec<float, 1>& M) noexcept;
template Vec<float, 7> bias_forces<float>(const Vec<float, 7>& q, const Vec<float, 7>& qd) noexcept;
template Vec<float, 1> energy<float>(const Vec<float, 7>& q, const Vec<float, 7>& qd) noexcept;

}  // namespace gen_one_ring
}  // namespace flightsim
