// Cross-check of the benchmark peers (SymPy- and GiNaC-generated solvers, the hand-written fixed-size
// Eigen solver in double and float) against the numeric reference model at seeded random states: a peer
// that disagrees would make the benchmarks meaningless.
#include <cmath>
#include <cstdint>
#include <random>
#include <sstream>
#include <string>

#include <catch2/catch.hpp>

#include "runtime/reference/reference.h"

#if defined(FLIGHTSIM_HAVE_HAND_PEER)
#include "peers/hand/hand_solver.hpp"
#endif
#if defined(FLIGHTSIM_HAVE_SYMPY_PEER)
#include "peers/sympy/sympy_solver.hpp"
#endif
#if defined(FLIGHTSIM_HAVE_GINAC_PEER)
#include "peers/ginac/ginac_solver.hpp"
#endif

namespace {

namespace ref = flightsim::ref;
namespace params = flightsim::params;

// Both sides evaluate the same formulas in double in different orders; rounding differences are a few
// ulps times the condition of the 6x6 leg system (order 10-100 here), i.e. about 1e-13 of the largest
// magnitude, so 1e-10 leaves room without hiding a wrong term (those show at order 1e-3 and above).
constexpr double kRelativeTolerance = 1e-10;
// A float peer starts from inputs rounded to float (relative error u = 6e-8) and rounds every operation:
// the same condition (<= 1e2) times a rounding chain of <= 10 dependent steps gives 6e-5; a wrong term
// still shows at 1e-3 and above.
constexpr double kFloatRelativeTolerance = 1e-4;
constexpr std::uint64_t kSeed = 0x5eed'2022'0029;
constexpr int kStates = 200;
// Newton from the home pose reaches these mild poses to machine precision in about five steps.
constexpr int kForwardKinematicsSteps = 12;

struct State {
  params::Vec9 q, qd, qdd;
};

/// |q1,q2| <= 0.1 m, |q3| <= 0.08 m, |q4..q6| <= 0.25 rad, q7..q9 any angle, rates and accelerations N(0,1).
State random_state(std::mt19937_64& rng) {
  constexpr double kPi = 3.14159265358979323846;
  const double bounds[9] = {0.1, 0.1, 0.08, 0.25, 0.25, 0.25, kPi, kPi, kPi};
  std::normal_distribution<double> normal(0.0, 1.0);
  State s;
  for (int i = 0; i < 9; ++i) {
    s.q(i) = std::uniform_real_distribution<double>(-bounds[i], bounds[i])(rng);
    s.qd(i) = normal(rng);
    s.qdd(i) = normal(rng);
  }
  return s;
}

std::string describe(int index, const State& s) {
  std::ostringstream text;
  text.precision(17);
  text << "state " << index << " of seed " << kSeed << "\n  q   = " << s.q.transpose()
       << "\n  qd  = " << s.qd.transpose() << "\n  qdd = " << s.qdd.transpose();
  return text.str();
}

template <typename M>
std::string to_text(const Eigen::MatrixBase<M>& m) {
  std::ostringstream text;
  text << m.format(Eigen::IOFormat(17, 0, ", ", "; ", "", "", "[", "]"));
  return text.str();
}

/// max |actual − expected| <= tolerance · max |expected|, reported with the state on failure.
template <typename A, typename E>
void check_close(const std::string& what, const Eigen::MatrixBase<A>& actual, const Eigen::MatrixBase<E>& expected,
                 int index, const State& s, double tolerance = kRelativeTolerance) {
  const double scale = expected.cwiseAbs().maxCoeff();
  const double error = (actual - expected).cwiseAbs().maxCoeff();
  INFO(what << " at " << describe(index, s) << "\n  actual   = " << to_text(actual)
            << "\n  expected = " << to_text(expected));
  CAPTURE(error, scale);
  CHECK(error <= tolerance * scale);
}

/// Runs every peer function against the reference at kStates seeded random states.
template <typename Peer>
void check_peer_against_reference(double tolerance = kRelativeTolerance) {
  const params::Params params = params::default_params();
  std::mt19937_64 rng(kSeed);
  for (int index = 0; index < kStates; ++index) {
    const State s = random_state(rng);
    const params::Vec6 pose = s.q.head<6>();
    const params::Vec6 pose_rate = s.qd.head<6>();
    check_close("leg_lengths", Peer::leg_lengths(pose), ref::leg_lengths(ref::mechanism_of(params), pose), index, s,
                tolerance);
    check_close("leg_jacobian", Peer::leg_jacobian(pose), ref::leg_jacobian(ref::mechanism_of(params), pose), index, s,
                tolerance);
    check_close("leg_rates", Peer::leg_rates(pose, pose_rate),
                ref::leg_rates(ref::mechanism_of(params), pose, pose_rate), index, s, tolerance);

    params::Vec6 forces;
    params::Vec3 torques;
    Peer::inverse_dynamics(s.q, s.qd, s.qdd, forces, torques);
    const params::Efforts expected = ref::inverse_dynamics(ref::mechanism_of(params), s.q, s.qd, s.qdd);
    check_close("inverse_dynamics F", forces, expected.F, index, s, tolerance);
    check_close("inverse_dynamics M", torques, expected.M, index, s, tolerance);

    const params::Vec6 legs = ref::leg_lengths(ref::mechanism_of(params), pose);
    const params::Vec6 solved = Peer::forward_kinematics(legs, params::Vec6::Zero(), kForwardKinematicsSteps);
    check_close("forward_kinematics", solved, pose, index, s, tolerance);
  }
}

#if defined(FLIGHTSIM_HAVE_HAND_PEER)
/// The hand-written peer in scalar T, seen through double: inputs rounded to T, results widened.
template <typename T>
struct HandPeer {
  template <int N>
  static Eigen::Matrix<T, N, 1> in(const Eigen::Matrix<double, N, 1>& v) {
    return v.template cast<T>();
  }

  static params::Vec6 leg_lengths(const params::Vec6& p) {
    return flightsim::peers::hand::leg_lengths(in(p)).template cast<double>();
  }
  static params::Mat6 leg_jacobian(const params::Vec6& p) {
    return flightsim::peers::hand::leg_jacobian(in(p)).template cast<double>();
  }
  static params::Vec6 leg_rates(const params::Vec6& p, const params::Vec6& r) {
    return flightsim::peers::hand::leg_rates(in(p), in(r)).template cast<double>();
  }
  static params::Vec6 forward_kinematics(const params::Vec6& legs, const params::Vec6& guess, int steps) {
    return flightsim::peers::hand::forward_kinematics(in(legs), in(guess), steps).template cast<double>();
  }
  static void inverse_dynamics(const params::Vec9& q, const params::Vec9& qd, const params::Vec9& qdd, params::Vec6& f,
                               params::Vec3& m) {
    Eigen::Matrix<T, 6, 1> forces;
    Eigen::Matrix<T, 3, 1> torques;
    flightsim::peers::hand::inverse_dynamics(in(q), in(qd), in(qdd), forces, torques);
    f = forces.template cast<double>();
    m = torques.template cast<double>();
  }
};

TEST_CASE("The hand-written peer agrees with the reference at seeded random states", "[crosscheck][peers]") {
  SECTION("double") { check_peer_against_reference<HandPeer<double>>(); }
  SECTION("float") { check_peer_against_reference<HandPeer<float>>(kFloatRelativeTolerance); }
}
#endif

#if defined(FLIGHTSIM_HAVE_SYMPY_PEER)
struct SympyPeer {
  static params::Vec6 leg_lengths(const params::Vec6& p) { return flightsim::peers::sympy::leg_lengths(p); }
  static params::Mat6 leg_jacobian(const params::Vec6& p) { return flightsim::peers::sympy::leg_jacobian(p); }
  static params::Vec6 leg_rates(const params::Vec6& p, const params::Vec6& r) {
    return flightsim::peers::sympy::leg_rates(p, r);
  }
  static params::Vec6 forward_kinematics(const params::Vec6& legs, const params::Vec6& guess, int steps) {
    return flightsim::peers::sympy::forward_kinematics(legs, guess, steps);
  }
  static void inverse_dynamics(const params::Vec9& q, const params::Vec9& qd, const params::Vec9& qdd, params::Vec6& f,
                               params::Vec3& m) {
    flightsim::peers::sympy::inverse_dynamics(q, qd, qdd, f, m);
  }
};

TEST_CASE("The SymPy peer agrees with the reference at seeded random states", "[crosscheck][peers]") {
  check_peer_against_reference<SympyPeer>();
}
#endif

#if defined(FLIGHTSIM_HAVE_GINAC_PEER)
struct GinacPeer {
  static params::Vec6 leg_lengths(const params::Vec6& p) { return flightsim::peers::ginac::leg_lengths(p); }
  static params::Mat6 leg_jacobian(const params::Vec6& p) { return flightsim::peers::ginac::leg_jacobian(p); }
  static params::Vec6 leg_rates(const params::Vec6& p, const params::Vec6& r) {
    return flightsim::peers::ginac::leg_rates(p, r);
  }
  static params::Vec6 forward_kinematics(const params::Vec6& legs, const params::Vec6& guess, int steps) {
    return flightsim::peers::ginac::forward_kinematics(legs, guess, steps);
  }
  static void inverse_dynamics(const params::Vec9& q, const params::Vec9& qd, const params::Vec9& qdd, params::Vec6& f,
                               params::Vec3& m) {
    flightsim::peers::ginac::inverse_dynamics(q, qd, qdd, f, m);
  }
};

TEST_CASE("The GiNaC peer agrees with the reference at seeded random states", "[crosscheck][peers]") {
  check_peer_against_reference<GinacPeer>();
}
#endif

}  // namespace
