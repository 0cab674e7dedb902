// Firmware - float robustness of the baked solver (flightsim::gen_default) on the host: float results
// agree with double along the paper's scenario and at the corners of the workspace box, and NaN or
// infinite inputs propagate into the outputs instead of trapping or turning into finite garbage.
//
// The double instantiation of the same generated code is the reference here (tests/crosscheck ties it
// to the hand-written ref:: model at 1e-12); comparing like with like isolates float rounding.
#include <algorithm>
#include <array>
#include <cfenv>
#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <catch2/catch.hpp>

#include "flightsim/default_solver.hpp"

namespace {

namespace gen = flightsim::gen_default;

// Float vs double, relative to the largest magnitude of the output. Rounding analysis: float's unit
// roundoff is u = 2^-24 = 6.0e-8; the longest dependency chains are a few hundred operations deep, so
// the worst-case bound n·u is ~1e-5, and the 6x6 / 9x9 solves (forward kinematics, dynamics) multiply
// input-rounding errors by their condition number, which is O(10) to O(100) over the box. 1e-4 (about
// 1700 u) leaves a margin of several times over the measured maxima (printed by `-s`), not orders.
constexpr double kFloatTolerance = 1e-4;

constexpr double kPi = 3.14159265358979323846;
constexpr double kPaperDuration = 50.0;  // s, MODEL.md "The paper's scenario"
constexpr int kPaperSamples = 501;       // every 0.1 s, t = 0 and t = 50 s included
// The workspace box of forward_kinematics' doc comment (m, rad); ring angles cover a full turn.
constexpr double kBoxPlanar = 0.1, kBoxHeave = 0.08, kBoxAngle = 0.25, kBoxRing = kPi;
constexpr double kBoxRate = 2.0;          // m/s, rad/s: the crosscheck's rate range U(-2, 2), at its edge
constexpr double kBoxAcceleration = 2.0;  // m/s², rad/s²

using Vector = Eigen::VectorXd;
using Vector9 = Eigen::Matrix<double, 9, 1>;

/// q (m, rad), q̇, q̈ of MODEL.md's nine coordinates.
struct State {
  Vector9 q = Vector9::Zero();
  Vector9 qd = Vector9::Zero();
  Vector9 qdd = Vector9::Zero();
};

/// MODEL.md "The paper's scenario": q_j = A_j sin(w_j t) with analytic derivatives.
State paper_state(double t) {
  constexpr double kSlow = kPi / 25.0, kFast = kPi / 2.0;  // rad/s
  const std::array<double, 9> amplitude{0.080, 0.040, 0.060, 0.1, 0.2, 0.0, 0.5, 0.5, 0.3};
  State s;
  for (int j = 0; j < 9; ++j) {
    const double w = j < 6 ? kSlow : kFast;
    const double a = amplitude[static_cast<std::size_t>(j)];
    s.q(j) = a * std::sin(w * t);
    s.qd(j) = a * w * std::cos(w * t);
    s.qdd(j) = -a * w * w * std::sin(w * t);
  }
  return s;
}

/// Corner `index` (bits 0..8) of the box in q; q̇ and q̈ at the edges of their ranges with sign
/// patterns tied to the corner (q̇ follows q's signs, q̈ opposes the next coordinate's), so the 512
/// corners also visit varied rate and acceleration directions.
State box_corner(unsigned index) {
  const std::array<double, 9> half_width{kBoxPlanar, kBoxPlanar, kBoxHeave, kBoxAngle, kBoxAngle,
                                         kBoxAngle,  kBoxRing,   kBoxRing,  kBoxRing};
  State s;
  for (int j = 0; j < 9; ++j) {
    const double sign = ((index >> j) & 1u) != 0 ? 1.0 : -1.0;
    const double next_sign = ((index >> ((j + 1) % 9)) & 1u) != 0 ? 1.0 : -1.0;
    s.q(j) = sign * half_width[static_cast<std::size_t>(j)];
    s.qd(j) = sign * kBoxRate;
    s.qdd(j) = -next_sign * kBoxAcceleration;
  }
  return s;
}

Vector join(std::initializer_list<Vector> parts) {
  Eigen::Index size = 0;
  for (const Vector& part : parts) size += part.size();
  Vector all(size);
  Eigen::Index offset = 0;
  for (const Vector& part : parts) {
    all.segment(offset, part.size()) = part;
    offset += part.size();
  }
  return all;
}

template <int N, typename T>
gen::Vec<T, N> slice(const Vector& inputs, Eigen::Index offset) {
  return inputs.segment<N>(offset).template cast<T>();
}

/// Any fixed-size result as a flat double vector (column-major).
template <typename Derived>
Vector flat(const Eigen::MatrixBase<Derived>& m) {
  const auto& plain = m.eval();
  Vector out(plain.size());
  for (Eigen::Index i = 0; i < plain.size(); ++i) out(i) = static_cast<double>(plain.data()[i]);
  return out;
}

// Each generated function with its inputs flattened into one vector, evaluated in scalar type T.
template <typename T>
Vector leg_lengths_of(const Vector& in) {
  return flat(gen::leg_lengths<T>(slice<6, T>(in, 0)));
}
template <typename T>
Vector leg_jacobian_of(const Vector& in) {
  return flat(gen::leg_jacobian<T>(slice<6, T>(in, 0)));
}
template <typename T>
Vector leg_rates_of(const Vector& in) {
  return flat(gen::leg_rates<T>(slice<6, T>(in, 0), slice<6, T>(in, 6)));
}
template <typename T>
Vector leg_accelerations_of(const Vector& in) {
  return flat(gen::leg_accelerations<T>(slice<6, T>(in, 0), slice<6, T>(in, 6), slice<6, T>(in, 12)));
}
template <typename T>
Vector forward_kinematics_of(const Vector& in) {
  return flat(gen::forward_kinematics<T>(slice<6, T>(in, 0), slice<6, T>(in, 6)));
}
template <typename T>
Vector assembly_mode_ok_of(const Vector& in) {
  return Vector::Constant(1, static_cast<double>(gen::assembly_mode_ok<T>(slice<6, T>(in, 0))));
}
template <typename T>
Vector gimbal_determinant_of(const Vector& in) {
  return Vector::Constant(1, static_cast<double>(gen::gimbal_determinant<T>(slice<9, T>(in, 0))));
}
template <typename T>
Vector inverse_dynamics_of(const Vector& in) {
  gen::Vec<T, 6> forces;
  gen::Vec<T, 3> torques;
  gen::inverse_dynamics<T>(slice<9, T>(in, 0), slice<9, T>(in, 9), slice<9, T>(in, 18), forces, torques);
  return join({flat(forces), flat(torques)});
}
template <typename T>
Vector forward_dynamics_of(const Vector& in) {
  return flat(
      gen::forward_dynamics<T>(slice<9, T>(in, 0), slice<9, T>(in, 9), slice<6, T>(in, 18), slice<3, T>(in, 24)));
}
template <typename T>
Vector mass_matrix_of(const Vector& in) {
  return flat(gen::mass_matrix<T>(slice<9, T>(in, 0)));
}
template <typename T>
Vector bias_forces_of(const Vector& in) {
  return flat(gen::bias_forces<T>(slice<9, T>(in, 0), slice<9, T>(in, 9)));
}
template <typename T>
Vector energy_of(const Vector& in) {
  return flat(gen::energy<T>(slice<9, T>(in, 0), slice<9, T>(in, 9)));
}

// The inputs of each function at a mechanism state.
Vector pose_inputs(const State& s) { return s.q.head<6>(); }
Vector pose_rate_inputs(const State& s) { return join({s.q.head<6>(), s.qd.head<6>()}); }
Vector pose_acceleration_inputs(const State& s) { return join({s.q.head<6>(), s.qd.head<6>(), s.qdd.head<6>()}); }
/// Measured legs of the state's pose, Newton started from the home pose as a firmware would at boot.
Vector leg_measurement_inputs(const State& s) {
  return join({flat(gen::leg_lengths<double>(s.q.head<6>())), Vector::Zero(6)});
}
Vector position_inputs(const State& s) { return s.q; }
Vector rate_inputs(const State& s) { return join({s.q, s.qd}); }
Vector motion_inputs(const State& s) { return join({s.q, s.qd, s.qdd}); }
/// The efforts that produce the state's q̈ (double inverse dynamics), so forward dynamics sees
/// realistic forces whose q̈ is known.
Vector effort_inputs(const State& s) { return join({s.q, s.qd, inverse_dynamics_of<double>(motion_inputs(s))}); }

struct FunctionCase {
  const char* name;
  Vector (*inputs_at)(const State&);
  Vector (*as_float)(const Vector&);
  Vector (*as_double)(const Vector&);
};

const std::array<FunctionCase, 12> kFunctions{{
    {"leg_lengths", pose_inputs, leg_lengths_of<float>, leg_lengths_of<double>},
    {"leg_jacobian", pose_inputs, leg_jacobian_of<float>, leg_jacobian_of<double>},
    {"leg_rates", pose_rate_inputs, leg_rates_of<float>, leg_rates_of<double>},
    {"leg_accelerations", pose_acceleration_inputs, leg_accelerations_of<float>, leg_accelerations_of<double>},
    {"forward_kinematics", leg_measurement_inputs, forward_kinematics_of<float>, forward_kinematics_of<double>},
    {"assembly_mode_ok", pose_inputs, assembly_mode_ok_of<float>, assembly_mode_ok_of<double>},
    {"gimbal_determinant", position_inputs, gimbal_determinant_of<float>, gimbal_determinant_of<double>},
    {"inverse_dynamics", motion_inputs, inverse_dynamics_of<float>, inverse_dynamics_of<double>},
    {"forward_dynamics", effort_inputs, forward_dynamics_of<float>, forward_dynamics_of<double>},
    {"mass_matrix", position_inputs, mass_matrix_of<float>, mass_matrix_of<double>},
    {"bias_forces", rate_inputs, bias_forces_of<float>, bias_forces_of<double>},
    {"energy", rate_inputs, energy_of<float>, energy_of<double>},
}};

/// One comparison: max |float − double| over the outputs, and max |double| (the scale).
struct Deviation {
  double error = 0.0;
  double scale = 0.0;
};

/// The float run sees the inputs rounded to float, as firmware would; the double run the exact ones.
Deviation float_deviation(const FunctionCase& f, const Vector& inputs) {
  const Vector reference = f.as_double(inputs);
  const Vector single = f.as_float(inputs.cast<float>().cast<double>());
  return {(single - reference).cwiseAbs().maxCoeff(), reference.cwiseAbs().maxCoeff()};
}

/// The largest deviation of `f` over `states`, relative to the largest |output| over all of them. Float
/// rounding scales with the intermediate quantities (leg forces of ~500 N against gravity), not with
/// the result, which can cancel to zero (q̈ = 0 at t = 0 of the paper's scenario): relative to one
/// state's own output the error would be unbounded there, so the output's range over the set is used.
template <typename States>
void check_float_agreement(const FunctionCase& f, const States& states) {
  double largest_error = 0.0, largest_scale = 0.0;
  std::string worst_at;
  for (const auto& [label, state] : states) {
    const Deviation d = float_deviation(f, f.inputs_at(state));
    largest_scale = std::max(largest_scale, d.scale);
    if (d.error > largest_error) {
      largest_error = d.error;
      worst_at = label;
    }
  }
  REQUIRE(largest_scale > 0.0);
  const double relative = largest_error / largest_scale;
  INFO(f.name << ": largest float error " << largest_error << " at " << worst_at
              << ", relative to the largest |output| " << largest_scale << ": " << relative << "; tolerance "
              << kFloatTolerance);
  CHECK(relative <= kFloatTolerance);
}

/// The labelled states of the paper's scenario and of the box corners.
std::vector<std::pair<std::string, State>> paper_states() {
  std::vector<std::pair<std::string, State>> states;
  for (int i = 0; i < kPaperSamples; ++i) {
    const double t = kPaperDuration * i / (kPaperSamples - 1);
    states.emplace_back("t = " + std::to_string(t) + " s", paper_state(t));
  }
  return states;
}

std::vector<std::pair<std::string, State>> box_states() {
  std::vector<std::pair<std::string, State>> states;
  for (unsigned corner = 0; corner < (1u << 9); ++corner)
    states.emplace_back("corner " + std::to_string(corner), box_corner(corner));
  return states;
}

/// A fixed, asymmetric state with every coordinate, rate and acceleration non-zero.
State generic_state() {
  State s;
  s.q << 0.031, -0.022, 0.017, 0.11, -0.14, 0.19, 0.7, -0.4, 1.1;
  s.qd << 0.3, -0.2, 0.1, 0.5, -0.4, 0.6, 1.5, -1.2, 0.9;
  s.qdd << -0.4, 0.5, -0.3, 0.8, 0.6, -0.7, 1.1, 0.9, -1.3;
  return s;
}

/// Poisons input `slot` and compares the outputs with the unpoisoned ones and with those after a finite
/// move of that input, which shows which outputs depend on it.
/// NaN: every output is NaN or provably independent of the slot (unchanged both times).
/// ±Inf: if any output depends on the slot, at least one output is non-finite, so a std::isfinite check
/// of the outputs detects the bad input. Outputs with a finite limit may take it (∂L_i/∂q2 = l_y/L_i → 0
/// as q1 → ∞), so only NaN is required to reach every dependent output.
void check_poison(const FunctionCase& f, bool use_float, const Vector& inputs, Eigen::Index slot, double poison) {
  const auto evaluate = use_float ? f.as_float : f.as_double;
  Vector poisoned = inputs, moved = inputs;
  poisoned(slot) = poison;
  moved(slot) += 0.01;
  const Vector base = evaluate(inputs), hit = evaluate(poisoned), other = evaluate(moved);
  const bool depends = (other.array() != base.array()).any();
  INFO(f.name << (use_float ? "<float>" : "<double>") << ": input " << slot << " = " << poison);
  if (std::isnan(poison)) {
    for (Eigen::Index k = 0; k < hit.size(); ++k) {
      INFO("output " << k << " = " << hit(k) << "; unpoisoned " << base(k) << ", with the input moved by 0.01 "
                     << other(k));
      CHECK((std::isnan(hit(k)) || (hit(k) == base(k) && other(k) == base(k))));
    }
  } else if (depends) {
    INFO("outputs " << hit.transpose());
    CHECK(!hit.allFinite());
  }
}

}  // namespace

TEST_CASE("Float results agree with double along the paper's scenario", "[firmware][robustness]") {
  const auto states = paper_states();
  for (const FunctionCase& f : kFunctions) check_float_agreement(f, states);
}

TEST_CASE("Float results agree with double at every corner of the workspace box", "[firmware][robustness]") {
  const auto states = box_states();
  for (const FunctionCase& f : kFunctions) check_float_agreement(f, states);
}

TEST_CASE("Valid inputs raise no invalid, divide-by-zero or overflow floating-point exception",
          "[firmware][robustness]") {
  // A raised flag on valid inputs would mean a NaN or Inf intermediate that happens to cancel out: on a
  // target that traps on FP exceptions (or checks the sticky FPSCR bits) that would be a false alarm.
  for (const auto& states : {paper_states(), box_states()}) {
    for (const FunctionCase& f : kFunctions) {
      for (const auto& [label, state] : states) {
        const Vector inputs = f.inputs_at(state);
        std::feclearexcept(FE_ALL_EXCEPT);
        const Vector single = f.as_float(inputs.cast<float>().cast<double>());
        const Vector reference = f.as_double(inputs);
        const int raised = std::fetestexcept(FE_INVALID | FE_DIVBYZERO | FE_OVERFLOW);
        INFO(f.name << " at " << label << ": raised FE_INVALID " << ((raised & FE_INVALID) != 0) << ", FE_DIVBYZERO "
                    << ((raised & FE_DIVBYZERO) != 0) << ", FE_OVERFLOW " << ((raised & FE_OVERFLOW) != 0));
        CHECK(raised == 0);
        CHECK((single.allFinite() && reference.allFinite()));
      }
    }
  }
}

TEST_CASE("A NaN input turns every output that depends on it into NaN and leaves the others unchanged",
          "[firmware][robustness]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const FunctionCase& f : kFunctions) {
    const Vector inputs = f.inputs_at(generic_state());
    for (Eigen::Index slot = 0; slot < inputs.size(); ++slot) {
      check_poison(f, true, inputs, slot, nan);
      check_poison(f, false, inputs, slot, nan);
    }
  }
}

TEST_CASE("An infinite input that matters makes some output non-finite, so checking the outputs catches it",
          "[firmware][robustness]") {
  const double inf = std::numeric_limits<double>::infinity();
  for (const FunctionCase& f : kFunctions) {
    const Vector inputs = f.inputs_at(generic_state());
    for (Eigen::Index slot = 0; slot < inputs.size(); ++slot) {
      for (const double poison : {inf, -inf}) {
        check_poison(f, true, inputs, slot, poison);
        check_poison(f, false, inputs, slot, poison);
      }
    }
  }
}
