// Solvers generated at build time by flightsim_generate_solver() from tests/crosscheck/offset_params.json
// (centre offset, off-diagonal inertias, other geometry), checked against ref:: with the same file.
#include <cstdint>
#include <string>

#include <catch2/catch.hpp>

#include "offset_solver.hpp"
#include "offset_solver_float.hpp"
#include "params/params.h"
#include "runtime/reference/reference.h"
#include "support/compare.h"
#include "support/random_state.h"

namespace {

using namespace flightsim;
using test_support::relative_error;
using test_support::State;
using test_support::WorstCase;

// Same bound and origin as the committed solvers' double checks (kinematics_test.cpp, dynamics_test.cpp):
// ≲ hundreds of ulps from well-conditioned evaluations (leg wrench and Jacobian conditions < 5), against
// the brief's 1e-12 relative to the output's largest entry.
constexpr double kDoubleTolerance = 1e-12;
// forward_dynamics ∘ inverse_dynamics: κ(M) < 70 times κ(leg wrenches) < 5 times eps·O(10) (dynamics_test.cpp).
constexpr double kRoundTripTolerance = 1e-10;
// Float: leg lengths ≲ 20 unit roundoffs of |l_i|² halved by the square root; efforts ≲ 100 roundoffs of the
// right-hand side times κ < 5 (see kinematics_test.cpp, dynamics_test.cpp). Baked constants are rounded
// to float once more, one extra unit roundoff.
constexpr double kFloatLengthTolerance = 1e-5;
constexpr double kFloatEffortTolerance = 1e-4;
// Forward kinematics: the generated solver's promise of 1e-12 m in leg length (forward_kinematics_test.cpp).
constexpr double kLegTolerance = 1e-12;  // m

constexpr std::uint64_t kSeed = 20220601;
constexpr int kStates = 200;

params::Params offset_params() { return params::load_params_file(FLIGHTSIM_CROSSCHECK_OFFSET_PARAMS); }

}  // namespace

TEST_CASE("The offset parameter file differs from the defaults in every respect the brief asks for", "[crosscheck]") {
  const params::Params p = offset_params();
  const params::Params d = params::default_params();
  CHECK(p.center_offset != d.center_offset);
  for (const double offset : p.center_offset) CHECK(offset != 0.0);
  for (const auto& inertia : {p.platform->inertia, p.rings[0].inertia, p.rings[1].inertia, p.rings[2].inertia}) {
    CHECK((inertia[3] != 0.0 && inertia[4] != 0.0 && inertia[5] != 0.0));
  }
  CHECK(p.hexagon->n1 != d.hexagon->n1);
  CHECK(p.hexagon->m1 != d.hexagon->m1);
  CHECK(p.hexagon->n2 != d.hexagon->n2);
  CHECK(p.hexagon->m2 != d.hexagon->m2);
  CHECK(p.h != d.h);
}

TEST_CASE("A solver generated at build time from a parameter file equals the reference with that file",
          "[crosscheck]") {
  const params::Params p = offset_params();
  const std::string label = "custom gen_offset vs ref, max relative error ";
  WorstCase lengths(label + "leg_lengths"), jacobian(label + "leg_jacobian"), rates(label + "leg_rates"),
      accelerations(label + "leg_accelerations"), forces(label + "inverse_dynamics F"),
      torques(label + "inverse_dynamics M"), mass(label + "mass_matrix"), bias(label + "bias_forces"),
      energy(label + "energy"), round_trip("custom gen_offset forward_dynamics(inverse_dynamics), max relative error"),
      fk_residual("custom gen_offset forward_kinematics from home, max leg residual (m)");
  const auto check = [](WorstCase& worst, double error, double tolerance) {
    CHECK(error <= tolerance);
    worst.update(error);
  };
  test_support::RandomStates random(kSeed);
  for (int n = 0; n < kStates; ++n) {
    const State s = random.state();
    const params::Vec6 pose = s.q.head<6>(), rate = s.qd.head<6>(), acc = s.qdd.head<6>();
    INFO("seed " << random.seed() << ", state " << n << ":\n" << test_support::describe(s));
    check(lengths, relative_error(gen_offset::leg_lengths(pose), ref::leg_lengths(ref::mechanism_of(p), pose)),
          kDoubleTolerance);
    check(jacobian, relative_error(gen_offset::leg_jacobian(pose), ref::leg_jacobian(ref::mechanism_of(p), pose)),
          kDoubleTolerance);
    check(rates, relative_error(gen_offset::leg_rates(pose, rate), ref::leg_rates(ref::mechanism_of(p), pose, rate)),
          kDoubleTolerance);
    check(accelerations,
          relative_error(gen_offset::leg_accelerations(pose, rate, acc),
                         ref::leg_accelerations(ref::mechanism_of(p), pose, rate, acc)),
          kDoubleTolerance);
    params::Vec6 F;
    params::Vec3 M;
    gen_offset::inverse_dynamics(s.q, s.qd, s.qdd, F, M);
    const params::Efforts expected = ref::inverse_dynamics(ref::mechanism_of(p), s.q, s.qd, s.qdd);
    check(forces, relative_error(F, expected.F), kDoubleTolerance);
    check(torques, relative_error(M, expected.M), kDoubleTolerance);
    check(mass, relative_error(gen_offset::mass_matrix(s.q), ref::mass_matrix(ref::mechanism_of(p), s.q)),
          kDoubleTolerance);
    check(bias, relative_error(gen_offset::bias_forces(s.q, s.qd), ref::bias_forces(ref::mechanism_of(p), s.q, s.qd)),
          kDoubleTolerance);
    check(energy, relative_error(gen_offset::energy(s.q, s.qd)(0), ref::energy(ref::mechanism_of(p), s.q, s.qd)),
          kDoubleTolerance);
    check(round_trip, relative_error(gen_offset::forward_dynamics(s.q, s.qd, F, M), s.qdd), kRoundTripTolerance);
    const params::Vec6 legs = ref::leg_lengths(ref::mechanism_of(p), pose);
    const params::Vec6 recovered = gen_offset::forward_kinematics(legs, params::Vec6(params::Vec6::Zero()));
    check(fk_residual, (ref::leg_lengths(ref::mechanism_of(p), recovered) - legs).cwiseAbs().maxCoeff(), kLegTolerance);
  }
  for (const WorstCase* w : {&lengths, &jacobian, &rates, &accelerations, &forces, &torques, &mass, &bias, &energy,
                             &round_trip, &fk_residual}) {
    w->report();
  }
}

TEST_CASE("A SCALAR float solver generated from the same file agrees within float rounding", "[crosscheck]") {
  const params::Params p = offset_params();
  WorstCase lengths("custom gen_offset_float leg_lengths vs ref, max relative error");
  WorstCase forces("custom gen_offset_float inverse_dynamics F vs ref, max relative error");
  WorstCase torques("custom gen_offset_float inverse_dynamics M vs ref, max relative error");
  test_support::RandomStates random(kSeed);
  for (int n = 0; n < kStates; ++n) {
    const State drawn = random.state();
    const Eigen::Matrix<float, 9, 1> q = drawn.q.cast<float>(), qd = drawn.qd.cast<float>(),
                                     qdd = drawn.qdd.cast<float>();
    const State s{q.cast<double>(), qd.cast<double>(), qdd.cast<double>()};
    INFO("seed " << random.seed() << ", state " << n << ":\n" << test_support::describe(s));
    // SCALAR float: plain functions of float, no template argument.
    const Eigen::Matrix<float, 6, 1> length = gen_offset_float::leg_lengths(q.head<6>());
    Eigen::Matrix<float, 6, 1> F;
    Eigen::Matrix<float, 3, 1> M;
    gen_offset_float::inverse_dynamics(q, qd, qdd, F, M);
    const params::Efforts expected = ref::inverse_dynamics(ref::mechanism_of(p), s.q, s.qd, s.qdd);
    const double errors[3] = {relative_error(length, ref::leg_lengths(ref::mechanism_of(p), s.q.head<6>())),
                              relative_error(F, expected.F), relative_error(M, expected.M)};
    CAPTURE(errors[0], errors[1], errors[2]);
    CHECK(errors[0] <= kFloatLengthTolerance);
    CHECK(errors[1] <= kFloatEffortTolerance);
    CHECK(errors[2] <= kFloatEffortTolerance);
    lengths.update(errors[0]);
    forces.update(errors[1]);
    torques.update(errors[2]);
  }
  for (const WorstCase* w : {&lengths, &forces, &torques}) w->report();
}
