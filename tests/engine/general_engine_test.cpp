// The CLI's generated engine (one compiled runtime-parameter solver per ring count) against its
// reference engine on random general mechanisms with 0, 1, 2 and 3 rings: 6-6, 3-3, 6-3 and 3-6 hinge
// layouts, random axes, every mass centre off its joint.
#include <Eigen/SVD>
#include <catch2/catch.hpp>

#include "reference/random_mechanism.h"
#include "runtime/engine/solver.h"
#include "support/compare.h"
#include "support/mechanism_params.h"

namespace {

using namespace flightsim;
using ref::testing::HingeLayout;
using test_support::relative_error;

// As tests/crosscheck/general_mechanism_test.cpp: kinematics a few hundred roundings of O(1) numbers;
// solved quantities that times the condition number of the system solved.
constexpr double kKinematicsTolerance = 1e-12;
constexpr double kSolvedPerCondition = 1e-13;

double condition(const Eigen::MatrixXd& a) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(a);
  return svd.singularValues()(0) / svd.singularValues()(svd.singularValues().size() - 1);
}

}  // namespace

TEST_CASE("The generated engine equals the reference engine on random mechanisms with 0 to 3 rings",
          "[engine][general]") {
  ref::testing::RandomMechanisms random(2026);
  for (int rings = 0; rings <= 3; ++rings) {
    for (const HingeLayout layout :
         {HingeLayout::SixSix, HingeLayout::ThreeThree, HingeLayout::SixThree, HingeLayout::ThreeSix}) {
      const ref::Mechanism mech = random.mechanism(layout, rings);
      const params::Params p = test_support::params_of(mech);
      const Solver generated(p, Engine::Generated), reference(p, Engine::Reference);
      for (int n = 0; n < 10; ++n) {
        const ref::testing::GeneralState s = random.state(mech);
        INFO(rings << " rings, " << ref::testing::layout_name(layout) << ", state " << n
                   << ": q = " << s.q.transpose());
        const params::Vec6 pose = s.q.head<6>(), rate = s.qd.head<6>(), acc = s.qdd.head<6>();
        CHECK(relative_error(generated.leg_lengths(pose), reference.leg_lengths(pose)) <= kKinematicsTolerance);
        CHECK(relative_error(generated.leg_jacobian(pose), reference.leg_jacobian(pose)) <= kKinematicsTolerance);
        CHECK(relative_error(generated.leg_rates(pose, rate), reference.leg_rates(pose, rate)) <= kKinematicsTolerance);
        CHECK(relative_error(generated.leg_accelerations(pose, rate, acc),
                             reference.leg_accelerations(pose, rate, acc)) <= kKinematicsTolerance);
        const double kappa = condition(ref::leg_line_matrix(mech, pose));
        const params::Efforts efforts = generated.inverse_dynamics(s.q, s.qd, s.qdd);
        const params::Efforts expected = reference.inverse_dynamics(s.q, s.qd, s.qdd);
        REQUIRE(efforts.M.size() == rings);
        CHECK(relative_error(efforts.F, expected.F) <= kSolvedPerCondition * kappa);
        if (rings > 0) CHECK(relative_error(efforts.M, expected.M) <= kSolvedPerCondition * kappa);
        // FD∘ID: the accelerations come back, to the mass matrix's and the leg system's conditioning.
        const double kappa_mass = condition(ref::mass_matrix(mech, s.q));
        CHECK(relative_error(generated.forward_dynamics(s.q, s.qd, efforts.F, efforts.M), s.qdd) <=
              kSolvedPerCondition * kappa_mass * kappa);
        CHECK(std::abs(generated.gimbal_determinant(s.q) - reference.gimbal_determinant(s.q)) <= kKinematicsTolerance);
      }
    }
  }
}
