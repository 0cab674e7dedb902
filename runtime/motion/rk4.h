// Motion - the classical fourth-order Runge–Kutta step for first-order systems ẋ = f(t, x).
//
// Fixed step on purpose: the closed-loop run samples on a uniform grid and the tests state error bounds
// in powers of the step (local error O(h⁵), global O(h⁴) for smooth f). RK4 is not symplectic, so on a
// conservative system the energy drifts, linearly in time and proportionally to h⁴; the energy test
// (tests/motion/forward_dynamics_test.cpp) measures exactly that.
#pragma once

#include <complex>

namespace flightsim {

/// One RK4 step of size h from (t, x); `f(t, x)` returns ẋ as a value of type State (any vector type
/// with + and scalar ·). Returns x(t + h) up to a local error O(h⁵). Calls f four times, at t, t + h/2
/// (twice) and t + h.
template <typename State, typename Rate>
State rk4_step(const Rate& f, double t, const State& x, double h) {
  const double half = 0.5 * h;
  const State k1 = f(t, x);
  const State k2 = f(t + half, State(x + half * k1));
  const State k3 = f(t + half, State(x + half * k2));
  const State k4 = f(t + h, State(x + h * k3));
  return State(x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4));
}

/// RK4's amplification factor R(z) = 1 + z + z²/2 + z³/6 + z⁴/24: one step maps a mode e^{λt} of a linear
/// system to R(hλ) times itself. |R(z)| <= 1 is RK4's stability region (on the negative real axis
/// down to z ≈ −2.785).
inline std::complex<double> rk4_amplification(std::complex<double> z) {
  return 1.0 + z * (1.0 + z * (0.5 + z * (1.0 / 6.0 + z / 24.0)));
}

}  // namespace flightsim
