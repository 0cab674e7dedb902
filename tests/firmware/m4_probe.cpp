// Firmware - the instruction-count probe: calls every float function of the baked default solver once
// per state at a few seeded states and prints each result bit-exactly, one line per call:
//   <function> <state> <hex bits of each output float>
// The same source runs on QEMU's Cortex-M4F (m4_startup.cpp, semihosting) and on the host
// (m4_probe_host.cpp), so m4_instruction_counts.py can check the emulated results against the
// host's and count the instructions each call executes on the M4.
//
// The solver's functions are declared extern templates and called through volatile function pointers:
// the calls then reach the out-of-line instantiations of cortex_m4f.cpp (the code the flash table
// measures), never a copy inlined into or instantiated in this driver. C++14, like the generated headers.
#include <cstdint>

#include "flightsim/default_solver.hpp"

extern "C" void firmware_write(const char* text);

namespace flightsim {
namespace gen_default {

extern template Vec<float, 6> solve_6x6<float>(const Eigen::Matrix<float, 6, 6>& A, const Vec<float, 6>& b) noexcept;
extern template Vec<float, 6> leg_lengths<float>(const Vec<float, 6>& pose) noexcept;
extern template Eigen::Matrix<float, 6, 6> leg_jacobian<float>(const Vec<float, 6>& pose) noexcept;
extern template Vec<float, 6> leg_rates<float>(const Vec<float, 6>& pose, const Vec<float, 6>& pose_rate) noexcept;
extern template Vec<float, 6> leg_accelerations<float>(const Vec<float, 6>& pose, const Vec<float, 6>& pose_rate,
                                                       const Vec<float, 6>& pose_acc) noexcept;
extern template Vec<float, 6> forward_kinematics_step<float>(const Vec<float, 6>& legs,
                                                             const Vec<float, 6>& pose) noexcept;
extern template Vec<float, 6> forward_kinematics<float>(const Vec<float, 6>& legs, const Vec<float, 6>& guess) noexcept;
extern template float assembly_mode_ok<float>(const Vec<float, 6>& pose) noexcept;
extern template void workspace_margin<float>(const Vec<float, 6>& pose, float& margin, float& limit) noexcept;
extern template float gimbal_determinant<float>(const Vec<float, 9>& q) noexcept;
extern template void inverse_dynamics<float>(const Vec<float, 9>& q, const Vec<float, 9>& qd, const Vec<float, 9>& qdd,
                                             Vec<float, 6>& F, Vec<float, 3>& M) noexcept;
extern template Vec<float, 9> forward_dynamics<float>(const Vec<float, 9>& q, const Vec<float, 9>& qd,
                                                      const Vec<float, 6>& F, const Vec<float, 3>& M) noexcept;
extern template Eigen::Matrix<float, 9, 9> mass_matrix<float>(const Vec<float, 9>& q) noexcept;
extern template Vec<float, 9> bias_forces<float>(const Vec<float, 9>& q, const Vec<float, 9>& qd) noexcept;
extern template Vec<float, 1> energy<float>(const Vec<float, 9>& q, const Vec<float, 9>& qd) noexcept;

}  // namespace gen_default
}  // namespace flightsim

namespace {

namespace gen = flightsim::gen_default;
using V3 = gen::Vec<float, 3>;
using V6 = gen::Vec<float, 6>;
using V9 = gen::Vec<float, 9>;
using M6 = Eigen::Matrix<float, 6, 6>;
using M9 = Eigen::Matrix<float, 9, 9>;

constexpr int kStates = 8;

/// Uniform floats in [-1, 1) from a 32-bit LCG; every step is exact in IEEE single precision, so the
/// M4 and the host draw bit-identical states.
class Draw {
 public:
  float next() {
    state_ = state_ * 1664525u + 1013904223u;
    return static_cast<float>(state_ >> 8) * (1.0f / 8388608.0f) - 1.0f;
  }

 private:
  std::uint32_t state_ = 20260101u;
};

struct State {
  V9 q, qd, qdd;
};

/// The benchmark pool's box: |q1|,|q2| <= 0.1 m, |q3| <= 0.08 m, |q4..q6| <= 0.25 rad, ring angles in
/// [-pi, pi), rates and accelerations in [-1, 1).
State draw_state(Draw& draw) {
  const float bounds[9] = {0.1f, 0.1f, 0.08f, 0.25f, 0.25f, 0.25f, 3.14159265f, 3.14159265f, 3.14159265f};
  State s;
  for (int i = 0; i < 9; ++i) s.q(i) = bounds[i] * draw.next();
  for (int i = 0; i < 9; ++i) s.qd(i) = draw.next();
  for (int i = 0; i < 9; ++i) s.qdd(i) = draw.next();
  return s;
}

void append_hex(char*& at, std::uint32_t bits) {
  const char* digits = "0123456789abcdef";
  *at++ = ' ';
  for (int shift = 28; shift >= 0; shift -= 4) *at++ = digits[(bits >> shift) & 0xFu];
}

/// One output line; `values` are the call's results in order.
void print(const char* function, int state, const float* values, int count) {
  char line[16 * 100];
  char* at = line;
  for (const char* c = function; *c != '\0';) *at++ = *c++;
  append_hex(at, static_cast<std::uint32_t>(state));
  for (int i = 0; i < count; ++i) {
    std::uint32_t bits;
    __builtin_memcpy(&bits, &values[i], sizeof bits);
    append_hex(at, bits);
  }
  *at++ = '\n';
  *at = '\0';
  firmware_write(line);
}

template <typename M>
void print(const char* function, int state, const M& m) {
  print(function, state, m.data(), static_cast<int>(m.size()));
}

}  // namespace

/// Entered from reset_handler on the M4 and from main on the host; returns the exit status.
int run_probe() {
  V6 (*volatile solve_6x6)(const M6&, const V6&) = &gen::solve_6x6<float>;
  V6 (*volatile leg_lengths)(const V6&) = &gen::leg_lengths<float>;
  M6 (*volatile leg_jacobian)(const V6&) = &gen::leg_jacobian<float>;
  V6 (*volatile leg_rates)(const V6&, const V6&) = &gen::leg_rates<float>;
  V6 (*volatile leg_accelerations)(const V6&, const V6&, const V6&) = &gen::leg_accelerations<float>;
  V6 (*volatile forward_kinematics_step)(const V6&, const V6&) = &gen::forward_kinematics_step<float>;
  V6 (*volatile forward_kinematics)(const V6&, const V6&) = &gen::forward_kinematics<float>;
  float (*volatile assembly_mode_ok)(const V6&) = &gen::assembly_mode_ok<float>;
  void (*volatile workspace_margin)(const V6&, float&, float&) = &gen::workspace_margin<float>;
  float (*volatile gimbal_determinant)(const V9&) = &gen::gimbal_determinant<float>;
  void (*volatile inverse_dynamics)(const V9&, const V9&, const V9&, V6&, V3&) = &gen::inverse_dynamics<float>;
  M9 (*volatile mass_matrix)(const V9&) = &gen::mass_matrix<float>;
  V9 (*volatile forward_dynamics)(const V9&, const V9&, const V6&, const V3&) = &gen::forward_dynamics<float>;
  V9 (*volatile bias_forces)(const V9&, const V9&) = &gen::bias_forces<float>;
  gen::Vec<float, 1> (*volatile energy)(const V9&, const V9&) = &gen::energy<float>;

  Draw draw;
  for (int k = 0; k < kStates; ++k) {
    const State s = draw_state(draw);
    const V6 pose = s.q.head<6>(), rate = s.qd.head<6>(), acc = s.qdd.head<6>();
    const V6 home = V6::Zero();

    const V6 legs = leg_lengths(pose);
    print("leg_lengths", k, legs);
    const M6 jacobian = leg_jacobian(pose);
    print("leg_jacobian", k, jacobian);
    print("solve_6x6", k, solve_6x6(jacobian, legs));
    print("leg_rates", k, leg_rates(pose, rate));
    print("leg_accelerations", k, leg_accelerations(pose, rate, acc));
    print("forward_kinematics_step", k, forward_kinematics_step(legs, home));
    print("forward_kinematics", k, forward_kinematics(legs, home));
    const float mode = assembly_mode_ok(pose);
    print("assembly_mode_ok", k, &mode, 1);
    float margin[2];
    workspace_margin(pose, margin[0], margin[1]);
    print("workspace_margin", k, margin, 2);
    const float gimbal = gimbal_determinant(s.q);
    print("gimbal_determinant", k, &gimbal, 1);
    V6 forces;
    V3 torques;
    inverse_dynamics(s.q, s.qd, s.qdd, forces, torques);
    print("inverse_dynamics", k, forces);
    print("inverse_dynamics_torques", k, torques);
    print("mass_matrix", k, mass_matrix(s.q));
    print("forward_dynamics", k, forward_dynamics(s.q, s.qd, forces, torques));
    print("bias_forces", k, bias_forces(s.q, s.qd));
    print("energy", k, energy(s.q, s.qd));
  }
  return 0;
}
