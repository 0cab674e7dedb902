// Benchmarks - kinematics kernels of the peers (benchmarks/peers): the hand-written fixed-size Eigen
// solver in double and float, and the SymPy and GiNaC solvers when they were built.
#include "benchmarks/kernel.h"
#include "generator/model/catalog.h"
#include "peers/hand/hand_solver.hpp"

#ifdef FLIGHTSIM_HAVE_SYMPY_PEER
#include "peers/sympy/sympy_solver.hpp"
#endif
#ifdef FLIGHTSIM_HAVE_GINAC_PEER
#include "peers/ginac/ginac_solver.hpp"
#endif

namespace flightsim::bench {
namespace {

// Like with like: the peers take as many Newton steps as the generated forward kinematics unrolls.
constexpr int kSteps = model::kForwardKinematicsSteps;

// One peer's functions in scalar T as template arguments (constants, so the calls inline like direct calls).
template <typename T, auto LegLengths, auto LegJacobian, auto LegRates, auto ForwardKinematics>
void add_peer(std::vector<Kernel>& out, const Pool& pool, const char* variant) {
  const States<T>& s = states_of<T>(pool);
  out.push_back({"leg_lengths", variant, [&s](std::size_t k, Sink& sink) { v6_of<T>(sink) = LegLengths(s.pose[k]); }});
  out.push_back(
      {"leg_jacobian", variant, [&s](std::size_t k, Sink& sink) { m6_of<T>(sink) = LegJacobian(s.pose[k]); }});
  out.push_back({"leg_rates", variant,
                 [&s](std::size_t k, Sink& sink) { v6_of<T>(sink) = LegRates(s.pose[k], s.pose_rate[k]); }});
  out.push_back({"forward_kinematics", variant, [&s](std::size_t k, Sink& sink) {
                   v6_of<T>(sink) = ForwardKinematics(s.legs[k], Vec6T<T>::Zero(), kSteps);
                 }});
}

template <typename T>
void add_hand_peer(std::vector<Kernel>& out, const Pool& pool, const char* variant) {
  add_peer<T, &peers::hand::leg_lengths<T>, &peers::hand::leg_jacobian<T>, &peers::hand::leg_rates<T>,
           &peers::hand::forward_kinematics<T>>(out, pool, variant);
}

}  // namespace

std::vector<Kernel> kinematics_peer_kernels(const Pool& pool) {
  std::vector<Kernel> out;
  add_hand_peer<double>(out, pool, kHand);
  add_hand_peer<float>(out, pool, kHandFloat);
#ifdef FLIGHTSIM_HAVE_SYMPY_PEER
  add_peer<double, &peers::sympy::leg_lengths, &peers::sympy::leg_jacobian, &peers::sympy::leg_rates,
           &peers::sympy::forward_kinematics>(out, pool, kSympy);
#endif
#ifdef FLIGHTSIM_HAVE_GINAC_PEER
  add_peer<double, &peers::ginac::leg_lengths, &peers::ginac::leg_jacobian, &peers::ginac::leg_rates,
           &peers::ginac::forward_kinematics>(out, pool, kGinac);
#endif
  return out;
}

}  // namespace flightsim::bench
