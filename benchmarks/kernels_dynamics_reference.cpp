// Benchmarks - dynamics kernels of the hand-written reference (flightsim::ref), double only.
#include "benchmarks/kernel.h"
#include "runtime/reference/reference.h"

namespace flightsim::bench {

std::vector<Kernel> dynamics_reference_kernels(const Pool& pool) {
  const States<double>& s = pool.d;
  const ref::Mechanism mech = ref::mechanism_of(pool.params);
  std::vector<Kernel> out;
  out.push_back({"inverse_dynamics", kReference, [&s, mech](std::size_t k, Sink& sink) {
                   const params::Efforts e = ref::inverse_dynamics(mech, s.q[k], s.qd[k], s.qdd[k]);
                   sink.v6 = e.F;
                   sink.v3 = e.M;
                 }});
  out.push_back({"forward_dynamics", kReference, [&s, mech](std::size_t k, Sink& sink) {
                   sink.v9 = ref::forward_dynamics(mech, s.q[k], s.qd[k], s.forces[k], s.torques[k]);
                 }});
  out.push_back(
      {"mass_matrix", kReference, [&s, mech](std::size_t k, Sink& sink) { sink.m9 = ref::mass_matrix(mech, s.q[k]); }});
  return out;
}

}  // namespace flightsim::bench
