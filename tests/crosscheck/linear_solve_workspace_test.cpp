// The generated solve_6x6 (Householder QR, flightsim/linear_solve.hpp) on the systems the solvers
// actually pose: the leg Jacobian of forward kinematics' Newton steps and the leg wrench matrix of
// inverse dynamics (columns s_i ; r_i x s_i, the transposed leg-line matrix), at 10^5 poses of the
// default machine's leg-limit workspace and at poses of random general mechanisms. Each solution is compared with
// FullPivLU on the same system, within the backward-stability bound of each pose's own condition number.
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>

#include <Eigen/LU>
#include <catch2/catch.hpp>

#include "flightsim/linear_solve.hpp"
#include "params/params.h"
#include "reference/random_mechanism.h"
#include "runtime/reference/reference.h"
#include "support/condition.h"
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

Vec6 right_hand_side(test_support::RandomStates& random) {
  Vec6 b;
  for (int i = 0; i < 6; ++i) b[i] = random.uniform(-1.0, 1.0);
  return b;
}

/// Largest error relative to its bound over the systems seen, with the worst system for the report.
struct Worst {
  double ratio = 0.0;
  std::string system;
  int systems = 0;
  void check(const std::string& what, const Mat6& a, const Vec6& b) {
    ++systems;
    const Vec6 x = gen_linear::solve_6x6(a, b);
    const Vec6 reference = a.fullPivLu().solve(b);
    const double bound = kStabilityFactor * test_support::condition_number(a) * 6 * kEps;
    const double measured = (x - reference).norm() / reference.norm() / bound;
    if (!(measured <= ratio)) {  // NaN too
      std::ostringstream text;
      text.precision(17);
      text << what << "\nA =\n"
           << a << "\nb = " << b.transpose() << "\ngenerated x = " << x.transpose()
           << "\nFullPivLU x = " << reference.transpose() << "\nerror / bound " << measured;
      ratio = std::isnan(measured) ? std::numeric_limits<double>::infinity() : measured;
      system = text.str();
    }
  }
  /// The two systems of one pose: the leg Jacobian (FK steps) and the wrench matrix (ID).
  void check_pose(const std::string& where, const ref::Mechanism& mech, const params::Vec6& pose,
                  test_support::RandomStates& random) {
    check(where + ", leg Jacobian", ref::leg_jacobian(mech, pose), right_hand_side(random));
    check(where + ", wrenches", ref::leg_line_matrix(mech, pose).transpose(), right_hand_side(random));
  }
  void require_within_bound(const std::string& what) const {
    WARN(what << ": " << systems << " systems, largest error " << ratio << " of its bound");
    INFO(system);
    CHECK(ratio <= 1.0);
  }
};

/// `poses` poses of the default machine's leg-limit workspace drawn from `seed`, each with its leg
/// Jacobian and wrench system.
void check_default_workspace(std::uint64_t seed, int poses, const std::string& what) {
  const params::Params p = params::default_params();
  const ref::Mechanism mech = ref::mechanism_of(p);
  test_support::RandomStates random(seed);
  Worst worst;
  for (int k = 0; k < poses; ++k) {
    const params::Vec6 pose = test_support::workspace_pose(p, random);
    worst.check_pose("seed " + std::to_string(seed) + ", pose " + std::to_string(k), mech, pose, random);
  }
  worst.require_within_bound(what);
}

}  // namespace

// 10^5 poses in two halves from separate seeds, so that ctest -j runs them side by side (the rejection
// sampling of the leg-limit workspace is most of the time, six minutes under ASan + UBSan in one piece).
TEST_CASE("solve_6x6 on the Jacobian and wrench systems of the default leg-limit workspace (poses 1 to 50000)",
          "[crosscheck]") {
  check_default_workspace(kWorkspaceSeed, kWorkspacePoses / 2, "default machine, first half");
}

TEST_CASE("solve_6x6 on the Jacobian and wrench systems of the default leg-limit workspace (poses 50001 to 100000)",
          "[crosscheck]") {
  check_default_workspace(kWorkspaceSeed + 2, kWorkspacePoses / 2, "default machine, second half");
}

TEST_CASE("solve_6x6 on the Jacobian and wrench systems of random general mechanisms", "[crosscheck]") {
  ref::testing::RandomMechanisms mechanisms(kMechanismSeed);
  test_support::RandomStates random(kWorkspaceSeed + 1);
  for (const auto layout : {ref::testing::HingeLayout::SixSix, ref::testing::HingeLayout::ThreeThree,
                            ref::testing::HingeLayout::SixThree, ref::testing::HingeLayout::ThreeSix}) {
    Worst worst;
    for (int m = 0; m < kMechanisms; ++m) {
      const ref::Mechanism mech = mechanisms.mechanism(layout, 0);
      for (int k = 0; k < kPosesPerMechanism; ++k) {
        const params::Vec6 pose = mechanisms.state(mech).q.head<6>();
        worst.check_pose("mechanism " + std::to_string(m) + ", pose " + std::to_string(k), mech, pose, random);
      }
    }
    worst.require_within_bound(ref::testing::layout_name(layout) + " mechanisms");
  }
}

}  // namespace flightsim
