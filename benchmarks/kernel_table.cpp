// Benchmarks - the kernel tables of each area, concatenated from the per-variant translation units.
#include "benchmarks/kernel.h"

namespace flightsim::bench {
namespace {

void append(std::vector<Kernel>& to, std::vector<Kernel> from) {
  for (Kernel& k : from) to.push_back(std::move(k));
}

}  // namespace

std::vector<Kernel> kinematics_kernels(const Pool& pool) {
  std::vector<Kernel> out = kinematics_generated_kernels(pool);
  append(out, kinematics_std_trig_kernels(pool));
  append(out, kinematics_reference_kernels(pool));
  append(out, kinematics_peer_kernels(pool));
  return out;
}

std::vector<Kernel> dynamics_kernels(const Pool& pool) {
  std::vector<Kernel> out = dynamics_generated_kernels(pool);
  append(out, dynamics_std_trig_kernels(pool));
  append(out, dynamics_reference_kernels(pool));
  append(out, dynamics_peer_kernels(pool));
  return out;
}

}  // namespace flightsim::bench
