// Benchmarks - kinematics kernels of the SymPy and GiNaC peers (benchmarks/peers), when they were built.
#include "benchmarks/kernel.h"
#include "generator/model/catalog.h"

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

// One peer's functions as template arguments (constants, so the calls inline like direct calls).
template <auto LegLengths, auto LegJacobian, auto LegRates, auto ForwardKinematics>
void add_peer(std::vector<Kernel>& out, const Pool& pool, const char* variant) {
  const States<double>& s = pool.d;
  out.push_back({"leg_lengths", variant, [&s](std::size_t k, Sink& sink) { sink.v6 = LegLengths(s.pose[k]); }});
  out.push_back({"leg_jacobian", variant, [&s](std::size_t k, Sink& sink) { sink.m6 = LegJacobian(s.pose[k]); }});
  out.push_back({"leg_rates", variant,
                 [&s](std::size_t k, Sink& sink) { sink.v6 = LegRates(s.pose[k], s.pose_rate[k]); }});
  out.push_back({"forward_kinematics", variant, [&s](std::size_t k, Sink& sink) {
                   sink.v6 = ForwardKinematics(s.legs[k], Vec6T<double>::Zero(), kSteps);
                 }});
}

}  // namespace

std::vector<Kernel> kinematics_peer_kernels([[maybe_unused]] const Pool& pool) {
  std::vector<Kernel> out;
#ifdef FLIGHTSIM_HAVE_SYMPY_PEER
  add_peer<&peers::sympy::leg_lengths, &peers::sympy::leg_jacobian, &peers::sympy::leg_rates,
           &peers::sympy::forward_kinematics>(out, pool, kSympy);
#endif
#ifdef FLIGHTSIM_HAVE_GINAC_PEER
  add_peer<&peers::ginac::leg_lengths, &peers::ginac::leg_jacobian, &peers::ginac::leg_rates,
           &peers::ginac::forward_kinematics>(out, pool, kGinac);
#endif
  return out;
}

}  // namespace flightsim::bench
