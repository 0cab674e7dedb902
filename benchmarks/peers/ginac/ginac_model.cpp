// GiNaC benchmark peer, model half: MODEL.md's equations as GiNaC expressions (see ginac_model.h).
#include "benchmarks/peers/ginac/ginac_model.h"

#include <cmath>
#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace flightsim::peers::ginac_gen {
namespace {

using GiNaC::ex;
using GiNaC::matrix;

/// Exact integer for integral values (zeros then vanish from products), else a double float.
ex number(const double value) {
  if (std::floor(value) == value && std::abs(value) < 1e9) {
    return GiNaC::numeric(static_cast<long>(value));
  }
  return GiNaC::numeric(value);
}

matrix vec3(const ex& x, const ex& y, const ex& z) { return matrix{{x}, {y}, {z}}; }

ex dot(const matrix& a, const matrix& b) { return a(0, 0) * b(0, 0) + a(1, 0) * b(1, 0) + a(2, 0) * b(2, 0); }

matrix cross(const matrix& a, const matrix& b) {
  return vec3(a(1, 0) * b(2, 0) - a(2, 0) * b(1, 0), a(2, 0) * b(0, 0) - a(0, 0) * b(2, 0),
              a(0, 0) * b(1, 0) - a(1, 0) * b(0, 0));
}

matrix column(const matrix& m, const unsigned c) { return vec3(m(0, c), m(1, c), m(2, c)); }

matrix rot_x(const ex& t) { return matrix{{1, 0, 0}, {0, cos(t), -sin(t)}, {0, sin(t), cos(t)}}; }
matrix rot_y(const ex& t) { return matrix{{cos(t), 0, sin(t)}, {0, 1, 0}, {-sin(t), 0, cos(t)}}; }
matrix rot_z(const ex& t) { return matrix{{cos(t), -sin(t), 0}, {sin(t), cos(t), 0}, {0, 0, 1}}; }

/// [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] (the tensor's own entries, MODEL.md "Inverse dynamics") as 3x3.
matrix inertia_tensor(const std::array<double, 6>& j) {
  return matrix{{number(j[0]), number(j[3]), number(j[4])},
                {number(j[3]), number(j[1]), number(j[5])},
                {number(j[4]), number(j[5]), number(j[2])}};
}

/// d/dt by the chain rule: Σ_j ∂e/∂q_j q̇_j + ∂e/∂q̇_j q̈_j.
ex time_derivative(const ex& e, const StateSymbols& state) {
  ex total = 0;
  for (std::size_t j = 0; j < state.q.size(); ++j) {
    total += e.diff(state.q[j]) * state.qd[j] + e.diff(state.qd[j]) * state.qdd[j];
  }
  return total;
}

matrix time_derivative(const matrix& m, const StateSymbols& state) {
  matrix out(m.rows(), m.cols());
  for (unsigned r = 0; r < m.rows(); ++r) {
    for (unsigned c = 0; c < m.cols(); ++c) out(r, c) = time_derivative(m(r, c), state);
  }
  return out;
}

/// GiNaC has no trigsimp: expand, rewrite sin² as 1 − cos², expand again (enough for one rotation).
ex simplify_trig(const ex& e) {
  const ex w = GiNaC::wild(0);
  return e.expand().subs(pow(sin(w), 2) == 1 - pow(cos(w), 2), GiNaC::subs_options::algebraic).expand();
}

struct BodyChain {
  std::vector<matrix> rotations, omegas;
};

/// R_k = R_{k−1} F_k with [ω_k]× = Ṙ_k R_kᵀ = [ω_{k−1}]× + R_{k−1} (Ḟ_k F_kᵀ) R_{k−1}ᵀ: each factor's
/// own angular velocity is derived by differentiating it, then rotated into B (MODEL.md "Kinematics").
BodyChain chain_angular_velocities(matrix rotation, matrix omega, const std::vector<matrix>& factors,
                                   const StateSymbols& state) {
  BodyChain chain;
  for (const matrix& factor : factors) {
    const matrix skew = time_derivative(factor, state).mul(factor.transpose());
    const matrix relative = vec3(simplify_trig(skew(2, 1)), simplify_trig(skew(0, 2)), simplify_trig(skew(1, 0)));
    omega = omega.add(rotation.mul(relative));
    rotation = rotation.mul(factor);
    chain.rotations.push_back(rotation);
    chain.omegas.push_back(omega);
  }
  return chain;
}

/// MODEL.md "Geometry" (eqs. 1–2, corrected): platform points a_i (first) and base points b_i.
std::pair<std::vector<matrix>, std::vector<matrix>> hinge_points(const PeerParams& p) {
  const double k = std::sqrt(3.0) / 6.0;
  const double a_xy[6][2] = {{k * (2 * p.n1 + p.m1), p.m1 / 2},       {k * (p.m1 - p.n1), (p.m1 + p.n1) / 2},
                             {-k * (p.n1 + 2 * p.m1), p.n1 / 2},      {-k * (p.n1 + 2 * p.m1), -p.n1 / 2},
                             {k * (p.m1 - p.n1), -(p.m1 + p.n1) / 2}, {k * (2 * p.n1 + p.m1), -p.m1 / 2}};
  const double b_xy[6][2] = {{k * (p.n2 + 2 * p.m2), p.n2 / 2},       {k * (p.n2 - p.m2), (p.m2 + p.n2) / 2},
                             {-k * (2 * p.n2 + p.m2), p.m2 / 2},      {-k * (2 * p.n2 + p.m2), -p.m2 / 2},
                             {k * (p.n2 - p.m2), -(p.m2 + p.n2) / 2}, {k * (p.n2 + 2 * p.m2), -p.n2 / 2}};
  std::vector<matrix> a, b;
  for (int i = 0; i < 6; ++i) {
    a.push_back(vec3(number(a_xy[i][0]), number(a_xy[i][1]), 0));
    b.push_back(vec3(number(b_xy[i][0]), number(b_xy[i][1]), 0));
  }
  return {a, b};
}

struct LegGeometry {
  matrix platform_rotation;
  std::vector<matrix> legs, arms;  ///< l_i and R_P a_i
};

/// MODEL.md "Kinematics": l_i = p + R_P a_i − b_i with p = (q1, q2, h + q3), R_P = Rx Ry Rz.
LegGeometry leg_geometry(const PeerParams& params, const StateSymbols& s) {
  const auto [a_points, b_points] = hinge_points(params);
  const matrix r_p = rot_x(s.q[3]).mul(rot_y(s.q[4])).mul(rot_z(s.q[5]));
  const matrix p = vec3(s.q[0], s.q[1], number(params.h) + s.q[2]);
  LegGeometry g{r_p, {}, {}};
  for (int i = 0; i < 6; ++i) {
    g.arms.push_back(r_p.mul(a_points[i]));
    g.legs.push_back(p.add(g.arms.back()).sub(b_points[i]));
  }
  return g;
}

/// MODEL.md "Inverse dynamics": Ḣ = J_w α + ω × (J_w ω), J_w = R J Rᵀ.
matrix rate_of_angular_momentum(const matrix& inertia, const matrix& rotation, const matrix& omega,
                                const matrix& alpha) {
  const matrix j_world = rotation.mul(inertia).mul(rotation.transpose());
  return j_world.mul(alpha).add(cross(omega, j_world.mul(omega)));
}

/// MODEL.md "Inverse dynamics (Newton–Euler, coupled)": fills A, b and M1..M3 of `out`.
void build_dynamics(const PeerParams& params, const StateSymbols& s, const LegGeometry& g, ModelOutputs& out) {
  const BodyChain platform = chain_angular_velocities(matrix{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, vec3(0, 0, 0),
                                                      {rot_x(s.q[3]), rot_y(s.q[4]), rot_z(s.q[5])}, s);
  const BodyChain rings = chain_angular_velocities(platform.rotations.back(), platform.omegas.back(),
                                                   {rot_x(s.q[6]), rot_y(s.q[7]), rot_z(s.q[8])}, s);
  const std::vector<matrix> rotations{g.platform_rotation, rings.rotations[0], rings.rotations[1], rings.rotations[2]};
  const std::vector<matrix> omegas{platform.omegas.back(), rings.omegas[0], rings.omegas[1], rings.omegas[2]};
  std::vector<matrix> h_dots;
  for (std::size_t k = 0; k < 4; ++k) {
    const auto& j = k == 0 ? params.platform_inertia : params.ring_inertias[k - 1];
    h_dots.push_back(
        rate_of_angular_momentum(inertia_tensor(j), rotations[k], omegas[k], time_derivative(omegas[k], s)));
  }
  std::vector<matrix> units;
  for (const matrix& l : g.legs) units.push_back(l.mul_scalar(1 / sqrt(dot(l, l))));  // s_i = l_i / L_i
  for (unsigned r = 0; r < 6; ++r) {
    for (unsigned c = 0; c < 6; ++c) {
      out.dynamics_matrix.push_back(r < 3 ? units[c](r, 0) : cross(g.arms[c], units[c])(r - 3, 0));
    }
  }
  const matrix gravity = vec3(0, 0, -number(params.gravity));
  const ex ring_mass = number(params.ring_masses[0] + params.ring_masses[1] + params.ring_masses[2]);
  const matrix p = vec3(s.q[0], s.q[1], number(params.h) + s.q[2]);
  const matrix offset = g.platform_rotation.mul(
      vec3(number(params.center_offset[0]), number(params.center_offset[1]), number(params.center_offset[2])));
  const matrix centre = p.add(offset);  // MODEL.md: c = p + R_P d
  const matrix ring_force = time_derivative(time_derivative(centre, s), s).sub(gravity).mul_scalar(ring_mass);
  const matrix force =
      time_derivative(time_derivative(p, s), s).sub(gravity).mul_scalar(number(params.platform_mass)).add(ring_force);
  const matrix moment = h_dots[0].add(h_dots[1]).add(h_dots[2]).add(h_dots[3]).add(cross(offset, ring_force));
  for (unsigned r = 0; r < 3; ++r) out.dynamics_rhs.push_back(force(r, 0));
  for (unsigned r = 0; r < 3; ++r) out.dynamics_rhs.push_back(moment(r, 0));
  // MODEL.md: ring torques about their joint axes R_P ex, R_1 ey, R_2 ez.
  out.ring_torques.push_back(dot(column(rotations[0], 0), h_dots[1].add(h_dots[2]).add(h_dots[3])));
  out.ring_torques.push_back(dot(column(rotations[1], 1), h_dots[2].add(h_dots[3])));
  out.ring_torques.push_back(dot(column(rotations[2], 2), h_dots[3]));
}

double number_at(const nlohmann::json& j, const std::string& key) {
  if (!j.contains(key) || !j.at(key).is_number())
    throw std::runtime_error("parameter file: missing number '" + key + "'");
  return j.at(key).get<double>();
}

std::array<double, 6> inertia_at(const nlohmann::json& body, const std::string& where) {
  if (!body.contains("inertia") || !body.at("inertia").is_array() || body.at("inertia").size() != 6) {
    throw std::runtime_error("parameter file: '" + where + ".inertia' must be 6 numbers");
  }
  return body.at("inertia").get<std::array<double, 6>>();
}

}  // namespace

StateSymbols::StateSymbols() {
  for (int i = 1; i <= 9; ++i) {
    q.emplace_back("q" + std::to_string(i));
    qd.emplace_back("qd" + std::to_string(i));
    qdd.emplace_back("qdd" + std::to_string(i));
  }
}

PeerParams load_peer_params(const std::string& path) {
  std::ifstream stream(path);
  if (!stream) throw std::runtime_error("cannot read parameter file '" + path + "'");
  const nlohmann::json j = nlohmann::json::parse(stream);
  PeerParams p;
  const nlohmann::json& geometry = j.at("geometry");
  p.n1 = number_at(geometry, "n1");
  p.m1 = number_at(geometry, "m1");
  p.n2 = number_at(geometry, "n2");
  p.m2 = number_at(geometry, "m2");
  p.h = number_at(geometry, "h");
  p.gravity = number_at(j, "gravity");
  p.platform_mass = number_at(j.at("platform"), "mass");
  p.platform_inertia = inertia_at(j.at("platform"), "platform");
  const nlohmann::json& turntable = j.at("turntable");
  if (turntable.contains("center_offset")) p.center_offset = turntable.at("center_offset").get<std::array<double, 3>>();
  for (std::size_t k = 0; k < 3; ++k) {
    const nlohmann::json& ring = turntable.at("rings").at(k);
    p.ring_masses[k] = number_at(ring, "mass");
    p.ring_inertias[k] = inertia_at(ring, "rings[" + std::to_string(k) + "]");
  }
  return p;
}

ModelOutputs build_model(const PeerParams& params, const StateSymbols& state) {
  ModelOutputs out;
  const LegGeometry g = leg_geometry(params, state);
  for (const matrix& l : g.legs) out.leg_lengths.push_back(sqrt(dot(l, l)));  // MODEL.md: L_i = |l_i|
  for (const ex& length : out.leg_lengths) {
    for (int j = 0; j < 6; ++j) out.leg_jacobian.push_back(length.diff(state.q[static_cast<std::size_t>(j)]));
  }
  for (const ex& length : out.leg_lengths) out.leg_rates.push_back(time_derivative(length, state));
  build_dynamics(params, state, g, out);
  return out;
}

}  // namespace flightsim::peers::ginac_gen
