// Cross-check of the generated kinematics (gen:: with Params, gen_default:: with baked defaults, double
// and float) against the hand-written reference ref:: at seeded random states.
#include <cstdint>
#include <string_view>
#include <type_traits>
#include <vector>

#include <catch2/catch.hpp>

#include "flightsim/default_solver.hpp"
#include "flightsim/solver.hpp"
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
using ParameterizedSolver = test_support::ParameterizedSolver<double>;
using BakedSolver = test_support::BakedSolver<double>;

// Two independent double evaluations of the same closed forms differ only by rounding. Every output is
// a short chain (≲ 600 operations after CSE, MODEL.md "Kinematics") of well-conditioned steps: the leg
// Jacobian's condition number stays below 5 over the box (measured over 20,000 states), there is no
// cancellation beyond l_i = p + R_P a_i − b_i with |l_i| ≈ 1 m against O(1 m) terms, so the expected
// discrepancy is some tens of ulps. 1e-12 relative to the output's largest entry (≈ 4500 ulps) is the
// brief's bound and leaves room for that without admitting any modelling error (those are O(1e-3) or
// larger: a wrong sign or a missing term changes a leg length by millimetres).
constexpr double kDoubleTolerance = 1e-12;
// Float: each component of l_i is a sum of ~6 products of O(1) terms and sin/cos (≤ 1 ulp each), so
// |l_i|² carries ≲ 20 unit roundoffs u = 2^-24 ≈ 6e-8 and the square root halves that: ≲ 1e-6. The
// brief's 1e-5 relative is an order of magnitude above that estimate.
constexpr double kFloatLengthTolerance = 1e-5;

constexpr std::uint64_t kDefaultsSeed = 20220201;
constexpr std::uint64_t kParamsSeed = 20220202;
constexpr std::uint64_t kFloatSeed = 20220203;
constexpr int kStates = 1000;
constexpr int kParameterSets = 10;  // × kStatesPerSet states = kStates
constexpr int kStatesPerSet = 100;

/// Generated minus reference, the four kinematic functions at one state, relative to the largest entry.
struct KinematicsErrors {
  double lengths, jacobian, rates, accelerations;
};

template <typename Solver>
KinematicsErrors kinematics_errors(const Solver& solver, const params::Params& p, const State& s) {
  const params::Vec6 pose = s.q.head<6>(), rate = s.qd.head<6>(), acc = s.qdd.head<6>();
  return {relative_error(solver.leg_lengths(pose), ref::leg_lengths(ref::mechanism_of(p), pose)),
          relative_error(solver.leg_jacobian(pose), ref::leg_jacobian(ref::mechanism_of(p), pose)),
          relative_error(solver.leg_rates(pose, rate), ref::leg_rates(ref::mechanism_of(p), pose, rate)),
          relative_error(solver.leg_accelerations(pose, rate, acc),
                         ref::leg_accelerations(ref::mechanism_of(p), pose, rate, acc))};
}

/// Worst errors of one solver over a sweep, reported under `label`.
class KinematicsSweep {
 public:
  explicit KinematicsSweep(const std::string& label)
      : lengths_(label + " leg_lengths"),
        jacobian_(label + " leg_jacobian"),
        rates_(label + " leg_rates"),
        accelerations_(label + " leg_accelerations") {}

  template <typename Solver>
  void check(const Solver& solver, const params::Params& p, const State& s) {
    const KinematicsErrors e = kinematics_errors(solver, p, s);
    CAPTURE(e.lengths, e.jacobian, e.rates, e.accelerations);
    CHECK(e.lengths <= kDoubleTolerance);
    CHECK(e.jacobian <= kDoubleTolerance);
    CHECK(e.rates <= kDoubleTolerance);
    CHECK(e.accelerations <= kDoubleTolerance);
    lengths_.update(e.lengths);
    jacobian_.update(e.jacobian);
    rates_.update(e.rates);
    accelerations_.update(e.accelerations);
  }

  void report() const {
    for (const WorstCase* w : {&lengths_, &jacobian_, &rates_, &accelerations_}) w->report();
  }

 private:
  WorstCase lengths_, jacobian_, rates_, accelerations_;
};

/// Every value of a generated Params<double>, in member order.
std::vector<double> values_of(gen::Params<double> p) {
  std::vector<double> out;
  gen::for_each_field(p, [&out](std::string_view, const auto& member) {
    if constexpr (std::is_same_v<std::decay_t<decltype(member)>, double>) {
      out.push_back(member);
    } else {
      for (Eigen::Index i = 0; i < member.size(); ++i) out.push_back(member.data()[i]);
    }
  });
  return out;
}

bool same_params(const gen::Params<double>& a, const gen::Params<double>& b) { return values_of(a) == values_of(b); }

}  // namespace

TEST_CASE("The random parameter sets are valid files with off-diagonal inertias and a centre offset", "[crosscheck]") {
  test_support::RandomStates random(kParamsSeed);
  for (int k = 0; k < 50; ++k) {
    const params::Params p = random.params();
    INFO("seed " << random.seed() << ", set " << k << ":\n" << test_support::describe(p));
    CHECK(params::parse_params(params::to_json_text(p), "<random>") == p);
    for (const auto& inertia : {p.platform->inertia, p.rings[0].inertia, p.rings[1].inertia, p.rings[2].inertia}) {
      CHECK(inertia[3] != 0.0);
      CHECK(inertia[4] != 0.0);
      CHECK(inertia[5] != 0.0);
    }
    for (const double d : p.center_offset) CHECK(d != 0.0);
  }
}

TEST_CASE("gen::default_params holds exactly the reference's default parameters", "[crosscheck]") {
  CHECK(same_params(gen::default_params<double>(), test_support::to_generated<double>(params::default_params())));
}

TEST_CASE("Generated kinematics equal the reference at 1000 random states with the defaults (gen and gen_default)",
          "[crosscheck]") {
  const params::Params p = params::default_params();
  const ParameterizedSolver parameterized{gen::default_params<double>()};
  KinematicsSweep gen_sweep("kinematics gen (defaults) vs ref, max relative error");
  KinematicsSweep baked_sweep("kinematics gen_default vs ref, max relative error");
  test_support::RandomStates random(kDefaultsSeed);
  for (int n = 0; n < kStates; ++n) {
    const State s = random.state();
    INFO("seed " << random.seed() << ", state " << n << ":\n" << test_support::describe(s));
    gen_sweep.check(parameterized, p, s);
    baked_sweep.check(BakedSolver{}, p, s);
  }
  gen_sweep.report();
  baked_sweep.report();
}

TEST_CASE("Generated kinematics equal the reference with non-default parameter sets through gen::Params",
          "[crosscheck]") {
  KinematicsSweep sweep("kinematics gen (random parameter sets) vs ref, max relative error");
  test_support::RandomStates random(kParamsSeed);
  for (int k = 0; k < kParameterSets; ++k) {
    const params::Params p = random.params();
    const ParameterizedSolver solver{test_support::to_generated<double>(p)};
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

TEST_CASE("Float instantiations give leg lengths within float rounding of the double reference", "[crosscheck]") {
  // The reference runs on the float-rounded pose and parameters, so only the float arithmetic is measured.
  const params::Params defaults = params::default_params();
  const params::Params defaults_as_float = test_support::rounded_to_float(defaults);
  const gen::Params<float> float_defaults = test_support::to_generated<float>(defaults);
  test_support::RandomStates random(kFloatSeed);
  const params::Params other = random.params();
  const params::Params other_as_float = test_support::rounded_to_float(other);
  const gen::Params<float> float_other = test_support::to_generated<float>(other);
  WorstCase gen_worst("leg_lengths gen<float> (defaults) vs ref, max relative error");
  WorstCase baked_worst("leg_lengths gen_default<float> vs ref, max relative error");
  WorstCase other_worst("leg_lengths gen<float> (random parameter set) vs ref, max relative error");
  for (int n = 0; n < kStates; ++n) {
    const Eigen::Matrix<float, 6, 1> pose = test_support::to_float(random.pose());
    const params::Vec6 exact_pose = test_support::to_double(pose);
    INFO("seed " << random.seed() << ", pose " << n << ": " << exact_pose.transpose());
    const double gen_error = relative_error(gen::leg_lengths(float_defaults, pose),
                                            ref::leg_lengths(ref::mechanism_of(defaults_as_float), exact_pose));
    // The baked header rounds constants derived from the exact defaults, so compare with those.
    const double baked_error =
        relative_error(gen_default::leg_lengths(pose), ref::leg_lengths(ref::mechanism_of(defaults), exact_pose));
    const double other_error = relative_error(gen::leg_lengths(float_other, pose),
                                              ref::leg_lengths(ref::mechanism_of(other_as_float), exact_pose));
    CHECK(gen_error <= kFloatLengthTolerance);
    CHECK(baked_error <= kFloatLengthTolerance);
    CHECK(other_error <= kFloatLengthTolerance);
    gen_worst.update(gen_error);
    baked_worst.update(baked_error);
    other_worst.update(other_error);
  }
  gen_worst.report();
  baked_worst.report();
  other_worst.report();
}
