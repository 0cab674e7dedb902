// Benchmarks - dynamics kernels of the peers (inverse dynamics only: the peers' brief stops there): the
// hand-written fixed-size Eigen solver in double and float, and the SymPy and GiNaC solvers when they
// were built.
#include "benchmarks/kernel.h"
#include "peers/hand/hand_solver.hpp"

#ifdef FLIGHTSIM_HAVE_SYMPY_PEER
#include "peers/sympy/sympy_solver.hpp"
#endif
#ifdef FLIGHTSIM_HAVE_GINAC_PEER
#include "peers/ginac/ginac_solver.hpp"
#endif

namespace flightsim::bench {
namespace {

// The peer's inverse_dynamics in scalar T as a template argument (a constant, so the call inlines like a
// direct one).
template <typename T, auto InverseDynamics>
void add_peer(std::vector<Kernel>& out, const Pool& pool, const char* variant) {
  const States<T>& s = states_of<T>(pool);
  out.push_back({"inverse_dynamics", variant, [&s](std::size_t k, Sink& sink) {
                   InverseDynamics(s.q[k], s.qd[k], s.qdd[k], v6_of<T>(sink), v3_of<T>(sink));
                 }});
}

}  // namespace

std::vector<Kernel> dynamics_peer_kernels(const Pool& pool) {
  std::vector<Kernel> out;
  add_peer<double, &peers::hand::inverse_dynamics<double>>(out, pool, kHand);
  add_peer<float, &peers::hand::inverse_dynamics<float>>(out, pool, kHandFloat);
#ifdef FLIGHTSIM_HAVE_SYMPY_PEER
  add_peer<double, &peers::sympy::inverse_dynamics>(out, pool, kSympy);
#endif
#ifdef FLIGHTSIM_HAVE_GINAC_PEER
  add_peer<double, &peers::ginac::inverse_dynamics>(out, pool, kGinac);
#endif
  return out;
}

}  // namespace flightsim::bench
