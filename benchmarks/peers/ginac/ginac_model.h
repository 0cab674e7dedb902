// GiNaC benchmark peer, model half: MODEL.md's leg kinematics and coupled inverse dynamics as GiNaC
// expressions, with every rate obtained by GiNaC's diff (as an outside GiNaC user would write it).
//
// Parameters are baked in as numbers: integral values become exact GiNaC integers (so a zero inertia
// product drops out of every product), others double-precision floats. Nothing here is printed or
// CSE'd; ginac_cse.h does that.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <ginac/ginac.h>

namespace flightsim::peers::ginac_gen {

/// Every value of an INTERFACE.md parameter file that the model uses (SI units).
struct PeerParams {
  double n1 = 0.90, m1 = 0.20, n2 = 1.30, m2 = 0.25, h = 1.00;  ///< m
  double gravity = 9.80665;                                     ///< m/s²
  double platform_mass = 80.0;                                  ///< kg
  std::array<double, 6> platform_inertia{12, 12, 22, 0, 0, 0};  ///< kg·m², [Ixx Iyy Izz Ixy Ixz Iyz]
  std::array<double, 3> center_offset{0, 0, 0};                 ///< m, platform frame
  std::array<double, 3> ring_masses{40.0, 30.0, 100.0};         ///< kg: outer, middle, inner
  std::array<std::array<double, 6>, 3> ring_inertias{{{9, 7, 7, 0, 0, 0}, {6, 7, 6, 0, 0, 0}, {14, 14, 10, 0, 0, 0}}};
};

/// The default values above are MODEL.md's "Default parameters"; this reads a parameter file instead.
/// Throws std::runtime_error naming the key if the file cannot be read or lacks a key.
PeerParams load_peer_params(const std::string& path);

/// The generalised coordinates q1..q9 and their first and second time derivatives as GiNaC symbols,
/// named q1.., qd1.., qdd1.. (the names the emitted C++ unpacks).
struct StateSymbols {
  std::vector<GiNaC::symbol> q, qd, qdd;  ///< 9 each
  StateSymbols();
};

/// The outputs of one emitted function, in emission order.
struct ModelOutputs {
  std::vector<GiNaC::ex> leg_lengths;      ///< L_i (6)
  std::vector<GiNaC::ex> leg_jacobian;     ///< ∂L_i/∂q_j, row-major (36)
  std::vector<GiNaC::ex> leg_rates;        ///< L̇_i over q1..q6, q̇1..q̇6 (6)
  std::vector<GiNaC::ex> dynamics_matrix;  ///< A of A F = b, row-major (36)
  std::vector<GiNaC::ex> dynamics_rhs;     ///< b (6)
  std::vector<GiNaC::ex> ring_torques;     ///< M1, M2, M3
};

/// Builds every output of MODEL.md "Kinematics" and "Inverse dynamics (Newton–Euler, coupled)" over
/// the symbols of `state`. Time derivatives use the chain rule over q, q̇ (q̈ appears linearly).
ModelOutputs build_model(const PeerParams& params, const StateSymbols& state);

}  // namespace flightsim::peers::ginac_gen
