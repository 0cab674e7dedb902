// Benchmarks - dynamics kernels of the SymPy and GiNaC peers (inverse dynamics only: the peers'
// brief stops there), when they were built.
#include "benchmarks/kernel.h"

#ifdef FLIGHTSIM_HAVE_SYMPY_PEER
#include "peers/sympy/sympy_solver.hpp"
#endif
#ifdef FLIGHTSIM_HAVE_GINAC_PEER
#include "peers/ginac/ginac_solver.hpp"
#endif

namespace flightsim::bench {
namespace {

// The peer's inverse_dynamics as a template argument (a constant, so the call inlines like a direct one).
template <auto InverseDynamics>
void add_peer(std::vector<Kernel>& out, const Pool& pool, const char* variant) {
  const States<double>& s = pool.d;
  out.push_back({"inverse_dynamics", variant, [&s](std::size_t k, Sink& sink) {
                   InverseDynamics(s.q[k], s.qd[k], s.qdd[k], sink.v6, sink.v3);
                 }});
}

}  // namespace

std::vector<Kernel> dynamics_peer_kernels([[maybe_unused]] const Pool& pool) {
  std::vector<Kernel> out;
#ifdef FLIGHTSIM_HAVE_SYMPY_PEER
  add_peer<&peers::sympy::inverse_dynamics>(out, pool, kSympy);
#endif
#ifdef FLIGHTSIM_HAVE_GINAC_PEER
  add_peer<&peers::ginac::inverse_dynamics>(out, pool, kGinac);
#endif
  return out;
}

}  // namespace flightsim::bench
