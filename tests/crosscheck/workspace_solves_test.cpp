// The solves the generated solvers pose, over the default machine's leg-limit workspace (10^5 poses)
// and over poses of random general mechanisms:
// - solve_6x6 (Householder QR, flightsim/linear_solve.hpp) on the leg Jacobian of forward kinematics'
//   Newton steps and on the leg wrench matrix (columns s_i ; r_i x s_i, the transposed leg-line matrix),
//   each solution compared with FullPivLU on the same system within the backward-stability bound of the
//   pose's own condition number;
// - inverse_dynamics, whose leg-force solve is written into the function on a system of its own
//   (moments about leg 1's platform hinge, columns scaled by the leg lengths), at the same poses with
//   random ring angles, rates and accelerations, against the reference within the bound of
//   general_mechanism_test.cpp: 1e-13 times the condition number of the wrench matrix about A. The
//   default machine's baked solver and the runtime-parameter solver (random mechanisms) both.
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <sstream>
#include <string>

#include <Eigen/LU>
#include <catch2/catch.hpp>

#include "flightsim/default_solver.hpp"
#include "flightsim/linear_solve.hpp"
#include "flightsim/solver.hpp"
#include "params/params.h"
#include "reference/random_mechanism.h"
#include "runtime/reference/reference.h"
#include "support/compare.h"
#include "support/condition.h"
#include "support/generated_params.h"
#include "support/mechanism_params.h"
#include "support/random_state.h"
#include "support/workspace_poses.h"

namespace flightsim {
namespace {

using Mat6 = Eigen::Matrix<double, 6, 6>;
using Vec6 = Eigen::Matrix<double, 6, 1>;

constexpr std::uint64_t kWorkspaceSeed = 20261222;
constexpr unsigned kMechanismSeed = 20261223;
constexpr int kWorkspacePoses = 100000;
constexpr int kMechanisms = 40;  // per layout
constexpr int kPosesPerMechanism = 500;
// Householder QR and FullPivLU are backward stable: each solution's relative error is at most
// ~ cond * n * eps (FullPivLU's times its growth, which stays near 1). A factor of 10 covers the
// constants and the sum of both errors, as in tests/sym/linear_solve_test.cpp.
constexpr double kStabilityFactor = 10.0;
constexpr double kEps = std::numeric_limits<double>::epsilon();

// Leg forces and ring torques of inverse_dynamics: the right-hand side's rounding (≲ 1e-13 relative)
// times the wrench matrix's condition number (tests/crosscheck/general_mechanism_test.cpp).
constexpr double kSolvedPerCondition = 1e-13;

Vec6 right_hand_side(test_support::RandomStates& random) {
  Vec6 b;
  for (int i = 0; i < 6; ++i) b[i] = random.uniform(-1.0, 1.0);
  return b;
}

/// The generated inverse dynamics of the mechanism under test: the default solver or gen:: with Params.
using InverseDynamics =
    std::function<void(const params::Vec9&, const params::Vec9&, const params::Vec9&, params::Vec6&, params::Vec3&)>;

/// Largest error relative to its bound over the cases seen, with the worst case for the report.
struct Worst {
  double ratio = 0.0;
  std::string worst_case;
  int cases = 0;
  void record(double measured, const std::function<std::string()>& describe) {
    ++cases;
    if (!(measured <= ratio)) {  // NaN too
      ratio = std::isnan(measured) ? std::numeric_limits<double>::infinity() : measured;
      worst_case = describe();
    }
  }
  void require_within_bound(const std::string& what) const {
    WARN(what << ": " << cases << " cases, largest error " << ratio << " of its bound");
    INFO(worst_case);
    CHECK(ratio <= 1.0);
  }
};

/// The three checks of one pose, each with its own worst case.
struct PoseChecks {
  Worst jacobian, wrenches, dynamics;
  InverseDynamics inverse_dynamics;

  /// solve_6x6 on A x = b, `condition` the condition number of A.
  void solve(Worst& worst, const std::string& what, const Mat6& a, const Vec6& b, double condition) {
    const Vec6 x = gen_linear::solve_6x6(a, b);
    const Vec6 reference = a.fullPivLu().solve(b);
    const double bound = kStabilityFactor * condition * 6 * kEps;
    worst.record((x - reference).norm() / reference.norm() / bound, [&] {
      std::ostringstream text;
      text.precision(17);
      text << what << "\nA =\n"
           << a << "\nb = " << b.transpose() << "\ngenerated x = " << x.transpose()
           << "\nFullPivLU x = " << reference.transpose();
      return text.str();
    });
  }
  void check_pose(const std::string& where, const ref::Mechanism& mech, const params::Vec6& pose,
                  test_support::RandomStates& random) {
    const Mat6 leg_jacobian = ref::leg_jacobian(mech, pose);
    solve(jacobian, where + ", leg Jacobian", leg_jacobian, right_hand_side(random),
          test_support::condition_number(leg_jacobian));
    const Mat6 wrench_matrix = ref::leg_line_matrix(mech, pose).transpose();
    const double wrench_condition = test_support::condition_number(wrench_matrix);  // both bounds below
    solve(wrenches, where + ", wrenches", wrench_matrix, right_hand_side(random), wrench_condition);
    const test_support::State m = random.state_at(pose);
    params::Vec6 F;
    params::Vec3 M;
    inverse_dynamics(m.q, m.qd, m.qdd, F, M);
    const params::Efforts expected = ref::inverse_dynamics(mech, m.q, m.qd, m.qdd);
    const double bound = kSolvedPerCondition * wrench_condition;
    const double measured =
        std::max(test_support::relative_error(F, expected.F), test_support::relative_error(M, expected.M)) / bound;
    dynamics.record(measured, [&] {
      std::ostringstream text;
      text.precision(17);
      text << where << ", inverse_dynamics\n"
           << test_support::describe(m) << "\ngenerated F = " << F.transpose() << ", M = " << M.transpose()
           << "\nreference F = " << expected.F.transpose() << ", M = " << expected.M.transpose();
      return text.str();
    });
  }
  void require_within_bound(const std::string& what) const {
    jacobian.require_within_bound(what + ", solve_6x6 on the leg Jacobian");
    wrenches.require_within_bound(what + ", solve_6x6 on the wrench matrix");
    dynamics.require_within_bound(what + ", inverse_dynamics");
  }
};

/// `poses` poses of the default machine's leg-limit workspace drawn from `seed`, each with its leg
/// Jacobian and wrench systems and an inverse-dynamics state.
void check_default_workspace(std::uint64_t seed, int poses, const std::string& what) {
  const params::Params p = params::default_params();
  const ref::Mechanism mech = ref::mechanism_of(p);
  test_support::RandomStates random(seed);
  PoseChecks checks{{}, {}, {}, [](const auto& q, const auto& qd, const auto& qdd, auto& F, auto& M) {
                      gen_default::inverse_dynamics(q, qd, qdd, F, M);
                    }};
  for (int k = 0; k < poses; ++k) {
    const params::Vec6 pose = test_support::workspace_pose(p, random);
    checks.check_pose("seed " + std::to_string(seed) + ", pose " + std::to_string(k), mech, pose, random);
  }
  checks.require_within_bound(what);
}

}  // namespace

// 10^5 poses in two halves from separate seeds, so that ctest -j runs them side by side (the rejection
// sampling of the leg-limit workspace is most of the time, six minutes under ASan + UBSan in one piece).
TEST_CASE("solve_6x6 and inverse_dynamics over the default leg-limit workspace (poses 1 to 50000)", "[crosscheck]") {
  check_default_workspace(kWorkspaceSeed, kWorkspacePoses / 2, "default machine, first half");
}

TEST_CASE("solve_6x6 and inverse_dynamics over the default leg-limit workspace (poses 50001 to 100000)",
          "[crosscheck]") {
  check_default_workspace(kWorkspaceSeed + 2, kWorkspacePoses / 2, "default machine, second half");
}

TEST_CASE("solve_6x6 and inverse_dynamics on random general mechanisms", "[crosscheck]") {
  ref::testing::RandomMechanisms mechanisms(kMechanismSeed);
  test_support::RandomStates random(kWorkspaceSeed + 1);
  for (const auto layout : {ref::testing::HingeLayout::SixSix, ref::testing::HingeLayout::ThreeThree,
                            ref::testing::HingeLayout::SixThree, ref::testing::HingeLayout::ThreeSix}) {
    PoseChecks checks;
    for (int m = 0; m < kMechanisms; ++m) {
      const ref::Mechanism mech = mechanisms.mechanism(layout, 3);
      const gen::Params<double> p = test_support::to_generated<double>(test_support::params_of(mech));
      checks.inverse_dynamics = [&p](const auto& q, const auto& qd, const auto& qdd, auto& F, auto& M) {
        gen::inverse_dynamics(p, q, qd, qdd, F, M);
      };
      for (int k = 0; k < kPosesPerMechanism; ++k) {
        const params::Vec6 pose = mechanisms.state(mech).q.head<6>();
        checks.check_pose("mechanism " + std::to_string(m) + ", pose " + std::to_string(k), mech, pose, random);
      }
    }
    checks.require_within_bound(ref::testing::layout_name(layout) + " mechanisms");
  }
}

}  // namespace flightsim
