// flightsim-codegen --trig auto: one float or double takes the standard library's sin and cos, packets
// take the kernel. So the auto solver's packets are the inline (default) solver's packets bit for bit,
// and its scalar calls differ from the inline solver's only by the two sin/cos implementations.
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include <catch2/catch.hpp>

#include "default_solver_auto_trig.hpp"
#include "flightsim/default_solver.hpp"
#include "params/params.h"
#include "runtime/batch/packet.h"
#include "runtime/reference/mechanism.h"
#include "support/random_state.h"

namespace flightsim {
namespace {

namespace automatic = gen_auto_trig;
namespace kernel = gen_default;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Vec9 = Eigen::Matrix<double, 9, 1>;

TEST_CASE("Under --trig auto sin_cos of one float or double is the standard library's, bit for bit", "[batch]") {
  for (const double x : {0.0, 0.25, -1.0, 3.0, 1e4}) {
    const automatic::SinCos<double> sc = automatic::sin_cos(x);
    CHECK(sc.sin == std::sin(x));
    CHECK(sc.cos == std::cos(x));
    const float xf = static_cast<float>(x);
    const automatic::SinCos<float> scf = automatic::sin_cos(xf);
    CHECK(scf.sin == std::sin(xf));
    CHECK(scf.cos == std::cos(xf));
    // The kernel stays reachable by name: sin_cos<double>, the inline solver's sin_cos.
    const automatic::SinCos<double> named = automatic::sin_cos<double>(x);
    const kernel::SinCos<double> inline_default = kernel::sin_cos(x);
    CHECK(named.sin == inline_default.sin);
    CHECK(named.cos == inline_default.cos);
  }
}

TEST_CASE("Under --trig auto packets take the kernel: the inline solver's packets bit for bit", "[batch]") {
  constexpr int N = batch::kDefaultLanes<double>;
  using Packet = batch::Packet<double, N>;
  test_support::RandomStates random(20261217);
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::Matrix<Packet, 9, 1> q, qd, qdd;
    for (int lane = 0; lane < N; ++lane) {
      const test_support::State s = random.state();
      for (int i = 0; i < 9; ++i) {
        q[i][lane] = s.q[i];
        qd[i][lane] = s.qd[i];
        qdd[i][lane] = s.qdd[i];
      }
    }
    const Eigen::Matrix<Packet, 6, 1> pose = q.head<6>();
    const auto lengths_auto = automatic::leg_lengths(pose), lengths_kernel = kernel::leg_lengths(pose);
    Eigen::Matrix<Packet, 6, 1> forces_auto, forces_kernel;
    Eigen::Matrix<Packet, 3, 1> torques_auto, torques_kernel;
    automatic::inverse_dynamics(q, qd, qdd, forces_auto, torques_auto);
    kernel::inverse_dynamics(q, qd, qdd, forces_kernel, torques_kernel);
    for (int lane = 0; lane < N; ++lane) {
      for (int i = 0; i < 6; ++i) {
        REQUIRE(lengths_auto[i][lane] == lengths_kernel[i][lane]);
        REQUIRE(forces_auto[i][lane] == forces_kernel[i][lane]);
      }
      for (int i = 0; i < 3; ++i) REQUIRE(torques_auto[i][lane] == torques_kernel[i][lane]);
    }
  }
}

// Scalar leg lengths: sin and cos of each angle differ by at most 2.25 ulp between the two (the kernel's
// 1.25 ulp bound plus glibc's < 1 ulp), i.e. by 2.25 eps relative. An entry of R_P is a sum of products
// of up to three of them (relative change <= 3 x 2.25 eps = 6.75 eps, first order), so R_P a_i moves by
// at most 6.75 eps sum_j |R_jk| |a_k| <= 6.75 eps sqrt(3) |a_i| per component, i.e. by
// 6.75 eps x 3 |a_i| in norm, and the leg length (a norm) by no more: |dL| <= 20.25 eps |a_i|. Asserted:
// 24 eps max |a_i|, the rest for the second-order terms; the other operations are the same in both.
TEST_CASE("Under --trig auto scalar leg lengths are within the bound the two sin/cos differ by", "[batch]") {
  const ref::Mechanism mechanism = ref::mechanism_of(params::default_params());
  double arm = 0;
  for (const Eigen::Vector3d& a : mechanism.platform_hinges) arm = std::max(arm, a.norm());
  const double tolerance = 24 * std::numeric_limits<double>::epsilon() * arm;
  test_support::RandomStates random(17);
  double worst = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Vec6 pose = random.state().q.head<6>();
    worst = std::max(worst, (automatic::leg_lengths(pose) - kernel::leg_lengths(pose)).cwiseAbs().maxCoeff());
  }
  INFO("largest difference " << worst << " m, tolerance " << tolerance << " m");
  CHECK(worst <= tolerance);
}

}  // namespace
}  // namespace flightsim
