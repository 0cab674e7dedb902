// Benchmarks - kinematics kernels of the hand-written reference (flightsim::ref), double only.
#include "benchmarks/kernel.h"
#include "runtime/reference/reference.h"

namespace flightsim::bench {

std::vector<Kernel> kinematics_reference_kernels(const Pool& pool) {
  const States<double>& s = pool.d;
  const ref::Mechanism mech = ref::mechanism_of(pool.params);
  std::vector<Kernel> out;
  out.push_back({"leg_lengths", kReference,
                 [&s, mech](std::size_t k, Sink& sink) { sink.v6 = ref::leg_lengths(mech, s.pose[k]); }});
  out.push_back({"leg_jacobian", kReference,
                 [&s, mech](std::size_t k, Sink& sink) { sink.m6 = ref::leg_jacobian(mech, s.pose[k]); }});
  out.push_back({"leg_rates", kReference,
                 [&s, mech](std::size_t k, Sink& sink) { sink.v6 = ref::leg_rates(mech, s.pose[k], s.pose_rate[k]); }});
  // The reference iterates to its default tolerance (1e-12 m) from the home pose, as a user would call it.
  out.push_back({"forward_kinematics", kReference, [&s, mech](std::size_t k, Sink& sink) {
                   const ref::FkResult r = ref::forward_kinematics(mech, s.legs[k], params::Vec6::Zero());
                   sink.v6 = r.pose;
                   sink.iterations = r.iterations;
                 }});
  return out;
}

}  // namespace flightsim::bench
