// Cross-check of the generated dynamics against the reference: inverse dynamics (double and float),
// mass matrix, bias forces, energy, forward ∘ inverse dynamics, and the mass matrix's definiteness.
#include <algorithm>
#include <cstdint>
#include <limits>
#include <numbers>
#include <vector>

#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>

#include "runtime/reference/reference.h"
#include "support/compare.h"
#include "support/generated_params.h"
#include "support/random_state.h"
#include "support/solvers.h"

namespace {

using namespace flightsim;
using test_support::relative_error;
using test_support::State;
using test_support::WorstCase;

// Generated vs reference in double. Both solve the same 6×6 leg system (MODEL.md eq. 25) whose wrench
// matrix has a condition number below 5 over the box (measured, 20,000 states), so rounding in either
// right-hand side (O(100) operations) is amplified by at most that: tens to hundreds of ulps of the
// largest force. The reference's M and h are assembled column by column from inverse dynamics and J_Lᵀ,
// the generated ones from symbolic derivatives: same conditioning argument. 1e-12 relative (≈ 4500 ulps)
// is the brief's bound; any modelling slip (a wrong inertia sign, a missing ring term) is ≥ 1e-6.
constexpr double kDoubleTolerance = 1e-12;
// Float inverse dynamics vs the double reference on the same (float-rounded) inputs: the right-hand side
// carries ≲ 100 unit roundoffs u = 6e-8 of its largest term and the 6×6 solve multiplies that by the
// condition number (< 5): ≲ 3e-5 relative. The brief's 1e-4 relative is three times that estimate.
constexpr double kFloatEffortTolerance = 1e-4;
// forward_dynamics ∘ inverse_dynamics: an LDLᵀ solve with κ(M) < 90 (measured: ≤ 88 over the box corners
// and the ring-angle grid of the definiteness test) after the 6×6 leg solve (κ < 5):
// ≲ 90·5·eps·O(10) ≈ 1e-12 relative to max |q̈|. The brief's 1e-10.
constexpr double kRoundTripTolerance = 1e-10;
// Generated vs reference forward dynamics: the two M and right-hand sides agree to ≲ 1e-13 relative (the
// checks above), the solve amplifies by κ(M) < 90: ≲ 1e-11 relative to max |q̈|.
constexpr double kForwardDynamicsTolerance = 1e-11;
// Symmetry of the generated M: each entry is a sum of O(100) rounded products, so mirrored entries may
// differ by ~100 ulps of max |M|; 1e-12 relative allows that and catches any asymmetric term.
constexpr double kSymmetryTolerance = 1e-12;
// Positive definiteness certified despite rounding: by Weyl's inequality a symmetric perturbation E moves
// every eigenvalue by ≤ ‖E‖₂ ≈ 9·100·eps·λ_max ≪ 1e-12·λ_max, so λ_min > 1e-12·λ_max proves λ_min > 0.
constexpr double kDefinitenessMargin = 1e-12;
// A modelling slip the comparisons must resolve: errors of at least this (a million times
// kDoubleTolerance) at every state. The slips below change efforts by O(1e-3) relative or more.
constexpr double kSlipFloor = 1e-6;

constexpr std::uint64_t kDefaultsSeed = 20220301;
constexpr std::uint64_t kParamsSeed = 20220302;
constexpr std::uint64_t kFloatSeed = 20220303;
constexpr std::uint64_t kRoundTripSeed = 20220304;
constexpr std::uint64_t kDefinitenessSeed = 20220305;
constexpr std::uint64_t kSlipSeed = 20220306;
constexpr int kStates = 1000;
constexpr int kParameterSets = 10;  // × kStatesPerSet = kStates
constexpr int kStatesPerSet = 100;

/// Worst errors of one solver's dynamics against the reference over a sweep.
class DynamicsSweep {
 public:
  explicit DynamicsSweep(const std::string& label)
      : forces_(label + " inverse_dynamics F"),
        torques_(label + " inverse_dynamics M"),
        mass_(label + " mass_matrix"),
        bias_(label + " bias_forces"),
        energy_(label + " energy"),
        forward_(label + " forward_dynamics") {}

  template <typename Solver>
  void check(const Solver& solver, const params::Params& p, const State& s) {
    const auto efforts = solver.inverse_dynamics(s.q, s.qd, s.qdd);
    const params::Efforts expected = ref::inverse_dynamics(ref::mechanism_of(p), s.q, s.qd, s.qdd);
    check_one(forces_, relative_error(efforts.F, expected.F), "F");
    check_one(torques_, relative_error(efforts.M, expected.M), "M");
    check_one(mass_, relative_error(solver.mass_matrix(s.q), ref::mass_matrix(ref::mechanism_of(p), s.q)),
              "mass matrix");
    check_one(bias_, relative_error(solver.bias_forces(s.q, s.qd), ref::bias_forces(ref::mechanism_of(p), s.q, s.qd)),
              "bias");
    check_one(energy_, relative_error(solver.energy(s.q, s.qd), ref::energy(ref::mechanism_of(p), s.q, s.qd)),
              "energy");
    const params::Vec9 expected_qdd = ref::forward_dynamics(ref::mechanism_of(p), s.q, s.qd, expected.F, expected.M);
    const double forward_error =
        relative_error(solver.forward_dynamics(s.q, s.qd, expected.F, expected.M), expected_qdd);
    INFO("forward_dynamics relative error " << forward_error);
    CHECK(forward_error <= kForwardDynamicsTolerance);
    forward_.update(forward_error);
  }

  void report() const {
    for (const WorstCase* w : {&forces_, &torques_, &mass_, &bias_, &energy_, &forward_}) w->report();
  }

 private:
  static void check_one(WorstCase& worst, double error, const char* what) {
    INFO(what << " relative error " << error);
    CHECK(error <= kDoubleTolerance);
    worst.update(error);
  }

  WorstCase forces_, torques_, mass_, bias_, energy_, forward_;
};

/// The parameter set with every off-diagonal inertia entry negated: what reading the file's entries as
/// products of inertia (instead of URDF tensor entries, INTERFACE.md) would do.
params::Params products_of_inertia(params::Params p) {
  const auto negate_off_diagonal = [](params::InertiaEntries& inertia) {
    for (std::size_t j = 3; j < 6; ++j) inertia[j] = -inertia[j];
  };
  negate_off_diagonal(p.platform->inertia);
  for (params::RingParams& ring : p.rings) negate_off_diagonal(ring.inertia);
  return p;
}

/// Largest relative error of F and M.
double effort_error(const test_support::GeneratedEfforts<double>& actual, const params::Efforts& expected) {
  return std::max(relative_error(actual.F, expected.F), relative_error(actual.M, expected.M));
}

/// Box corners (all 64 sign patterns of pose_box()) and the home pose.
std::vector<params::Vec6> corner_poses() {
  std::vector<params::Vec6> poses{params::Vec6::Zero()};
  for (int pattern = 0; pattern < 64; ++pattern) {
    params::Vec6 pose;
    for (int j = 0; j < 6; ++j) pose[j] = ((pattern >> j) & 1 ? 1.0 : -1.0) * test_support::pose_box()[j];
    poses.push_back(pose);
  }
  return poses;
}

/// λ_min/λ_max of the symmetric part of M after checking M's symmetry; λ_min/λ_max is 1/κ(M).
template <typename Solver>
double check_definite(const Solver& solver, const params::Vec9& q) {
  const params::Mat9 m = solver.mass_matrix(q);
  const double asymmetry = relative_error(m.transpose(), m);
  INFO("q = " << q.transpose() << "\nasymmetry " << asymmetry);
  CHECK(asymmetry <= kSymmetryTolerance);
  const Eigen::SelfAdjointEigenSolver<params::Mat9> eigen(0.5 * (m + m.transpose()), Eigen::EigenvaluesOnly);
  const double ratio = eigen.eigenvalues()[0] / eigen.eigenvalues()[8];
  INFO("eigenvalues " << eigen.eigenvalues().transpose());
  CHECK(ratio > kDefinitenessMargin);
  return ratio;
}

}  // namespace

TEST_CASE("Generated dynamics equal the reference at 1000 random states with the defaults (gen and gen_default)",
          "[crosscheck]") {
  const params::Params p = params::default_params();
  const test_support::ParameterizedSolver<double> parameterized{gen::default_params<double>()};
  DynamicsSweep gen_sweep("dynamics gen (defaults) vs ref, max relative error");
  DynamicsSweep baked_sweep("dynamics gen_default vs ref, max relative error");
  test_support::RandomStates random(kDefaultsSeed);
  for (int n = 0; n < kStates; ++n) {
    const State s = random.state();
    INFO("seed " << random.seed() << ", state " << n << ":\n" << test_support::describe(s));
    gen_sweep.check(parameterized, p, s);
    baked_sweep.check(test_support::BakedSolver<double>{}, p, s);
  }
  gen_sweep.report();
  baked_sweep.report();
}

TEST_CASE("Generated dynamics equal the reference with non-default parameter sets through gen::Params",
          "[crosscheck]") {
  DynamicsSweep sweep("dynamics gen (random parameter sets) vs ref, max relative error");
  test_support::RandomStates random(kParamsSeed);
  for (int k = 0; k < kParameterSets; ++k) {
    const params::Params p = random.params();
    const test_support::ParameterizedSolver<double> solver{test_support::to_generated<double>(p)};
    for (int n = 0; n < kStatesPerSet; ++n) {
      const State s = random.state();
      INFO("seed " << random.seed() << ", set " << k << ", state " << n << ":\n"
                   << test_support::describe(p) << "\n"
                   << test_support::describe(s));
      sweep.check(solver, p, s);
    }
  }
  sweep.report();
}

TEST_CASE("Float inverse dynamics agree with the double reference within float rounding", "[crosscheck]") {
  const params::Params defaults = params::default_params();
  const params::Params defaults_as_float = test_support::rounded_to_float(defaults);
  const test_support::ParameterizedSolver<float> parameterized{test_support::to_generated<float>(defaults)};
  const test_support::BakedSolver<float> baked;
  WorstCase gen_forces("inverse_dynamics gen<float> F vs ref, max relative error");
  WorstCase gen_torques("inverse_dynamics gen<float> M vs ref, max relative error");
  WorstCase baked_forces("inverse_dynamics gen_default<float> F vs ref, max relative error");
  WorstCase baked_torques("inverse_dynamics gen_default<float> M vs ref, max relative error");
  test_support::RandomStates random(kFloatSeed);
  for (int n = 0; n < kStates; ++n) {
    const State drawn = random.state();
    const Eigen::Matrix<float, 9, 1> q = drawn.q.cast<float>(), qd = drawn.qd.cast<float>(),
                                     qdd = drawn.qdd.cast<float>();
    const State s{q.cast<double>(), qd.cast<double>(), qdd.cast<double>()};
    INFO("seed " << random.seed() << ", state " << n << ":\n" << test_support::describe(s));
    // The parameterized solver sees float-rounded parameters; the baked one rounds constants derived
    // from the exact defaults.
    const params::Efforts expected_rounded =
        ref::inverse_dynamics(ref::mechanism_of(defaults_as_float), s.q, s.qd, s.qdd);
    const params::Efforts expected_exact = ref::inverse_dynamics(ref::mechanism_of(defaults), s.q, s.qd, s.qdd);
    const auto from_gen = parameterized.inverse_dynamics(q, qd, qdd);
    const auto from_baked = baked.inverse_dynamics(q, qd, qdd);
    const double errors[4] = {
        relative_error(from_gen.F, expected_rounded.F), relative_error(from_gen.M, expected_rounded.M),
        relative_error(from_baked.F, expected_exact.F), relative_error(from_baked.M, expected_exact.M)};
    CAPTURE(errors[0], errors[1], errors[2], errors[3]);
    for (const double e : errors) CHECK(e <= kFloatEffortTolerance);
    gen_forces.update(errors[0]);
    gen_torques.update(errors[1]);
    baked_forces.update(errors[2]);
    baked_torques.update(errors[3]);
  }
  for (const WorstCase* w : {&gen_forces, &gen_torques, &baked_forces, &baked_torques}) w->report();
}

TEST_CASE("Generated forward dynamics inverts generated inverse dynamics at 1000 random states", "[crosscheck]") {
  test_support::RandomStates random(kRoundTripSeed);
  const params::Params other = random.params();
  const test_support::ParameterizedSolver<double> with_defaults{gen::default_params<double>()};
  const test_support::ParameterizedSolver<double> with_other{test_support::to_generated<double>(other)};
  const test_support::BakedSolver<double> baked;
  WorstCase gen_worst("forward_dynamics(inverse_dynamics) gen (defaults), max relative error in qdd");
  WorstCase baked_worst("forward_dynamics(inverse_dynamics) gen_default, max relative error in qdd");
  WorstCase other_worst("forward_dynamics(inverse_dynamics) gen (random parameter set), max relative error in qdd");
  const auto round_trip = [](const auto& solver, const State& s) {
    const auto efforts = solver.inverse_dynamics(s.q, s.qd, s.qdd);
    return relative_error(solver.forward_dynamics(s.q, s.qd, efforts.F, efforts.M), s.qdd);
  };
  for (int n = 0; n < kStates; ++n) {
    const State s = random.state();
    INFO("seed " << random.seed() << ", state " << n << ":\n"
                 << test_support::describe(s) << "\nother parameters:\n"
                 << test_support::describe(other));
    const double errors[3] = {round_trip(with_defaults, s), round_trip(baked, s), round_trip(with_other, s)};
    CAPTURE(errors[0], errors[1], errors[2]);
    for (const double e : errors) CHECK(e <= kRoundTripTolerance);
    gen_worst.update(errors[0]);
    baked_worst.update(errors[1]);
    other_worst.update(errors[2]);
  }
  for (const WorstCase* w : {&gen_worst, &baked_worst, &other_worst}) w->report();
}

TEST_CASE("The generated mass matrix is symmetric positive definite over the box and all ring angles", "[crosscheck]") {
  // Ring angles on a grid of π/4 over a full turn each (so q8 = ±π/2, the gimbal singularity, is
  // included: the rings are separate bodies, so M stays definite there), at the box corners and home,
  // then random states for everything in between.
  test_support::RandomStates random(kDefinitenessSeed);
  const params::Params other = random.params();
  const test_support::ParameterizedSolver<double> with_defaults{gen::default_params<double>()};
  const test_support::ParameterizedSolver<double> with_other{test_support::to_generated<double>(other)};
  const test_support::BakedSolver<double> baked;
  INFO("other parameters:\n" << test_support::describe(other));
  WorstCase worst_inverse_condition("mass matrix max condition number lambda_max/lambda_min over box and ring angles");
  const auto check_all = [&](const params::Vec9& q) {
    for (const double ratio :
         {check_definite(with_defaults, q), check_definite(baked, q), check_definite(with_other, q)}) {
      worst_inverse_condition.update(1.0 / ratio);
    }
  };
  constexpr double kStep = std::numbers::pi / 4;
  for (const params::Vec6& pose : corner_poses()) {
    for (int i = -4; i < 4; ++i) {
      for (int j = -4; j < 4; ++j) {
        for (int k = -4; k < 4; k += 2) {
          params::Vec9 q;
          q << pose, i * kStep, j * kStep, k * kStep;
          check_all(q);
        }
      }
    }
  }
  for (int n = 0; n < kStates; ++n) check_all(random.state().q);
  worst_inverse_condition.report();
}

TEST_CASE("The inverse-dynamics comparison resolves modelling slips far beyond its tolerance", "[crosscheck]") {
  // The paper's simplification (rings' angular momentum dropped from the leg forces, MODEL.md erratum 6)
  // and the product-of-inertia sign convention are the two slips most likely in a hand derivation; the
  // cross-check must see each of them at every state, not just on average.
  test_support::RandomStates random(kSlipSeed);
  const params::Params p = random.params();
  const test_support::ParameterizedSolver<double> solver{test_support::to_generated<double>(p)};
  INFO("seed " << random.seed() << ", parameters:\n" << test_support::describe(p));
  double smallest_coupling = std::numeric_limits<double>::infinity(), largest_coupling = 0;
  double smallest_sign = std::numeric_limits<double>::infinity();
  for (int n = 0; n < kStates; ++n) {
    const State s = random.state();
    INFO("state " << n << ":\n" << test_support::describe(s));
    const auto efforts = solver.inverse_dynamics(s.q, s.qd, s.qdd);
    const double coupling = effort_error(
        efforts, ref::inverse_dynamics(ref::mechanism_of(p), s.q, s.qd, s.qdd, ref::Coupling::PaperNeglected));
    const double sign =
        effort_error(efforts, ref::inverse_dynamics(ref::mechanism_of(products_of_inertia(p)), s.q, s.qd, s.qdd));
    CHECK(coupling >= kSlipFloor);
    CHECK(sign >= kSlipFloor);
    smallest_coupling = std::min(smallest_coupling, coupling);
    largest_coupling = std::max(largest_coupling, coupling);
    smallest_sign = std::min(smallest_sign, sign);
  }
  test_support::report("inverse_dynamics vs ref with the paper's neglected ring coupling, min relative difference",
                       smallest_coupling);
  test_support::report("inverse_dynamics vs ref with the paper's neglected ring coupling, max relative difference",
                       largest_coupling);
  test_support::report("inverse_dynamics vs ref with off-diagonal inertia signs flipped, min relative difference",
                       smallest_sign);
}
