// Generated solvers for general mechanisms (MODEL.md "General mechanisms") against the reference: the
// runtime-parameter solver (gen::, three rings) on random mechanisms with 3-D hinge points, coincident
// joints, random axes and off-centre masses; and solvers baked at build time from the parameter files in
// tests/crosscheck/mechanisms/ (a 6-6 with tilted axes, a plain 6-3 hexapod, a two-axis turntable with an
// off-centre cabin, one ring about a tilted axis, a kinematics-only file).
#include <cstdint>
#include <string>

#include <catch2/catch.hpp>

#include "flightsim/solver.hpp"
#include "general_6_6_solver.hpp"
#include "hexapod_6_3_solver.hpp"
#include "kinematics_only_solver.hpp"
#include "one_ring_solver.hpp"
#include "params/params.h"
#include "reference/random_mechanism.h"
#include "runtime/reference/reference.h"
#include "support/compare.h"
#include "support/condition.h"
#include "support/generated_params.h"
#include "support/mechanism_params.h"
#include "two_axis_cabin_solver.hpp"

namespace {

using namespace flightsim;
using ref::testing::GeneralState;
using ref::testing::HingeLayout;
using test_support::relative_error;

// Kinematics: a few hundred roundings of O(1) numbers, independent of the conditioning (as the default
// machine's 1e-12, kinematics_test.cpp).
constexpr double kKinematicsTolerance = 1e-12;
// Mass matrix, bias, energy: sums of products without a solve, same bound.
constexpr double kDynamicsTermsTolerance = 1e-12;
// Leg forces come from a 6x6 solve: the error of the right-hand side (≲ 1e-13 relative, hundreds of ulps)
// times the condition number κ of the leg wrench matrix, computed per pose; ring torques add the leg-free
// sums and share the same bound.
constexpr double kSolvedPerCondition = 1e-13;
// forward_dynamics ∘ inverse_dynamics: κ(M) κ(wrenches) times the same 1e-13.
constexpr double kRoundTripPerCondition = 1e-13;

/// The leg wrench matrix (columns s_i ; r_i × s_i) at the pose, whose condition bounds the leg-force error.
double wrench_condition(const ref::Mechanism& mech, const params::Vec6& pose) {
  return test_support::condition_number(ref::leg_line_matrix(mech, pose));
}

/// Every function of a solver with `Rings` rings (and dynamics unless kinematics-only) against the
/// reference at `s`.
template <int Rings, typename Solver>
void check_against_reference(const Solver& solver, const ref::Mechanism& mech, const GeneralState& s) {
  constexpr int N = 6 + Rings;
  using VecN = Eigen::Matrix<double, N, 1>;
  const params::Vec6 pose = s.q.head<6>(), rate = s.qd.head<6>(), acc = s.qdd.head<6>();
  CHECK(relative_error(solver.leg_lengths(pose), ref::leg_lengths(mech, pose)) <= kKinematicsTolerance);
  CHECK(relative_error(solver.leg_jacobian(pose), ref::leg_jacobian(mech, pose)) <= kKinematicsTolerance);
  CHECK(relative_error(solver.leg_rates(pose, rate), ref::leg_rates(mech, pose, rate)) <= kKinematicsTolerance);
  CHECK(relative_error(solver.leg_accelerations(pose, rate, acc), ref::leg_accelerations(mech, pose, rate, acc)) <=
        kKinematicsTolerance);
  if constexpr (Solver::kDynamics) {
    const VecN q = s.q, qd = s.qd, qdd = s.qdd;
    const ref::Efforts expected = ref::inverse_dynamics(mech, s.q, s.qd, s.qdd);
    params::Vec6 F;
    Eigen::Matrix<double, Rings == 0 ? 1 : Rings, 1> M = decltype(M)::Zero();
    solver.inverse_dynamics(q, qd, qdd, F, M);
    const double kappa = wrench_condition(mech, pose);
    CAPTURE(kappa);
    CHECK(relative_error(F, expected.F) <= kSolvedPerCondition * kappa);
    if constexpr (Rings > 0) CHECK(relative_error(M, expected.M) <= kSolvedPerCondition * kappa);
    const auto mass = solver.mass_matrix(q);
    CHECK(relative_error(mass, ref::mass_matrix(mech, s.q)) <= kDynamicsTermsTolerance);
    CHECK(relative_error(solver.bias_forces(q, qd), ref::bias_forces(mech, s.q, s.qd)) <= kDynamicsTermsTolerance);
    CHECK(relative_error(solver.energy(q, qd), ref::energy(mech, s.q, s.qd)) <= kDynamicsTermsTolerance);
    const double kappa_mass = test_support::condition_number(mass);
    CAPTURE(kappa_mass);
    CHECK(relative_error(solver.forward_dynamics(q, qd, F, M), qdd) <= kRoundTripPerCondition * kappa_mass * kappa);
  }
  if constexpr (Solver::kDynamics && Rings == 3) {
    CHECK(std::abs(solver.gimbal_determinant(VecN(s.q)) - ref::gimbal_determinant(mech, s.q)) <= kKinematicsTolerance);
  }
}

/// Forwarders to one generated namespace, so one check serves every solver.
#define FLIGHTSIM_BAKED_KINEMATICS(NS)                                                                         \
  static params::Vec6 leg_lengths(const params::Vec6& p) { return NS::leg_lengths(p); }                        \
  static params::Mat6 leg_jacobian(const params::Vec6& p) { return NS::leg_jacobian(p); }                      \
  static params::Vec6 leg_rates(const params::Vec6& p, const params::Vec6& r) { return NS::leg_rates(p, r); }  \
  static params::Vec6 leg_accelerations(const params::Vec6& p, const params::Vec6& r, const params::Vec6& a) { \
    return NS::leg_accelerations(p, r, a);                                                                     \
  }
#define FLIGHTSIM_BAKED_DYNAMICS(NS)                    \
  template <typename... A>                              \
  static void inverse_dynamics(A&&... a) {              \
    NS::inverse_dynamics(std::forward<A>(a)...);        \
  }                                                     \
  template <typename Q>                                 \
  static auto mass_matrix(const Q& q) {                 \
    return NS::mass_matrix(q);                          \
  }                                                     \
  template <typename Q>                                 \
  static auto bias_forces(const Q& q, const Q& qd) {    \
    return NS::bias_forces(q, qd);                      \
  }                                                     \
  template <typename Q>                                 \
  static double energy(const Q& q, const Q& qd) {       \
    return NS::energy(q, qd)(0);                        \
  }                                                     \
  template <typename... A>                              \
  static auto forward_dynamics(A&&... a) {              \
    return NS::forward_dynamics(std::forward<A>(a)...); \
  }

struct General66 {
  static constexpr bool kDynamics = true;
  FLIGHTSIM_BAKED_KINEMATICS(gen_general_6_6)
  FLIGHTSIM_BAKED_DYNAMICS(gen_general_6_6)
  template <typename Q>
  static double gimbal_determinant(const Q& q) {
    return gen_general_6_6::gimbal_determinant(q);
  }
};
struct Hexapod63 {
  static constexpr bool kDynamics = true;
  FLIGHTSIM_BAKED_KINEMATICS(gen_hexapod_6_3)
  static void inverse_dynamics(const params::Vec6& q, const params::Vec6& qd, const params::Vec6& qdd, params::Vec6& F,
                               Eigen::Matrix<double, 1, 1>&) {
    F = gen_hexapod_6_3::inverse_dynamics(q, qd, qdd);  // no rings: the leg forces are the one result
  }
  template <typename Q>
  static auto mass_matrix(const Q& q) {
    return gen_hexapod_6_3::mass_matrix(q);
  }
  template <typename Q>
  static auto bias_forces(const Q& q, const Q& qd) {
    return gen_hexapod_6_3::bias_forces(q, qd);
  }
  template <typename Q>
  static double energy(const Q& q, const Q& qd) {
    return gen_hexapod_6_3::energy(q, qd)(0);
  }
  static params::Vec6 forward_dynamics(const params::Vec6& q, const params::Vec6& qd, const params::Vec6& F,
                                       const Eigen::Matrix<double, 1, 1>&) {
    return gen_hexapod_6_3::forward_dynamics(q, qd, F);
  }
};
struct TwoAxisCabin {
  static constexpr bool kDynamics = true;
  FLIGHTSIM_BAKED_KINEMATICS(gen_two_axis_cabin)
  FLIGHTSIM_BAKED_DYNAMICS(gen_two_axis_cabin)
};
struct OneRing {
  static constexpr bool kDynamics = true;
  FLIGHTSIM_BAKED_KINEMATICS(gen_one_ring)
  FLIGHTSIM_BAKED_DYNAMICS(gen_one_ring)
};
struct KinematicsOnly {
  static constexpr bool kDynamics = false;
  FLIGHTSIM_BAKED_KINEMATICS(gen_kinematics_only)
};

/// The runtime-parameter solver of the committed solver.hpp with one mechanism's Params<T>.
struct Parameterized {
  static constexpr bool kDynamics = true;
  gen::Params<double> p;
  params::Vec6 leg_lengths(const params::Vec6& pose) const { return gen::leg_lengths(p, pose); }
  params::Mat6 leg_jacobian(const params::Vec6& pose) const { return gen::leg_jacobian(p, pose); }
  params::Vec6 leg_rates(const params::Vec6& pose, const params::Vec6& r) const { return gen::leg_rates(p, pose, r); }
  params::Vec6 leg_accelerations(const params::Vec6& pose, const params::Vec6& r, const params::Vec6& a) const {
    return gen::leg_accelerations(p, pose, r, a);
  }
  template <typename... A>
  void inverse_dynamics(A&&... a) const {
    gen::inverse_dynamics(p, std::forward<A>(a)...);
  }
  template <typename Q>
  auto mass_matrix(const Q& q) const {
    return gen::mass_matrix(p, q);
  }
  template <typename Q>
  auto bias_forces(const Q& q, const Q& qd) const {
    return gen::bias_forces(p, q, qd);
  }
  template <typename Q>
  double energy(const Q& q, const Q& qd) const {
    return gen::energy(p, q, qd)(0);
  }
  template <typename... A>
  auto forward_dynamics(A&&... a) const {
    return gen::forward_dynamics(p, std::forward<A>(a)...);
  }
  template <typename Q>
  double gimbal_determinant(const Q& q) const {
    return gen::gimbal_determinant(p, q);
  }
};

ref::Mechanism mechanism_file(const char* name) {
  return ref::mechanism_of(params::load_params_file(std::string(FLIGHTSIM_MECHANISMS_DIR) + "/" + name));
}

template <int Rings, typename Solver>
void check_file(const Solver& solver, const char* file) {
  const ref::Mechanism mech = mechanism_file(file);
  REQUIRE(mech.ring_count() == Rings);
  ref::testing::RandomMechanisms random(20261217);
  for (int n = 0; n < 100; ++n) {
    const GeneralState s = random.state(mech);
    INFO(file << ", state " << n << ": q = " << s.q.transpose());
    check_against_reference<Rings>(solver, mech, s);
  }
}

}  // namespace

TEST_CASE("The runtime-parameter solver equals the reference on random general mechanisms", "[crosscheck][general]") {
  ref::testing::RandomMechanisms random(7);
  for (const HingeLayout layout :
       {HingeLayout::SixSix, HingeLayout::ThreeThree, HingeLayout::SixThree, HingeLayout::ThreeSix}) {
    for (int m = 0; m < 5; ++m) {
      const ref::Mechanism mech = random.mechanism(layout, 3);
      const Parameterized solver{test_support::to_generated<double>(test_support::params_of(mech))};
      for (int n = 0; n < 20; ++n) {
        const GeneralState s = random.state(mech);
        INFO(ref::testing::layout_name(layout) << " mechanism " << m << ", state " << n << ": q = " << s.q.transpose());
        check_against_reference<3>(solver, mech, s);
      }
    }
  }
}

TEST_CASE("Solvers baked from general parameter files equal the reference", "[crosscheck][general]") {
  SECTION("6-6 hinge points, three rings about tilted axes, every mass centre off its joint") {
    check_file<3>(General66{}, "general_6_6.json");
  }
  SECTION("plain 6-3 hexapod") { check_file<0>(Hexapod63{}, "hexapod_6_3.json"); }
  SECTION("two-axis turntable with an off-centre cabin") { check_file<2>(TwoAxisCabin{}, "two_axis_cabin.json"); }
  SECTION("one ring about a tilted axis") { check_file<1>(OneRing{}, "one_ring.json"); }
  SECTION("kinematics only") { check_file<0>(KinematicsOnly{}, "kinematics_only.json"); }
}
