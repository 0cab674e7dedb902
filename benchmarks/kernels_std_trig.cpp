// Benchmarks - leg_lengths and inverse_dynamics of the default machine generated with --trig std
// (std::sin / std::cos), next to the committed gen_default, which calls its inline sin_cos kernel.
#include "benchmarks/kernel.h"
#include "default_solver_std_trig.hpp"

namespace flightsim::bench {
namespace {

namespace std_trig = gen_default_std_trig;

template <typename T>
void add_kinematics(std::vector<Kernel>& out, const Pool& pool, const char* variant) {
  const States<T>& s = states_of<T>(pool);
  out.push_back({"leg_lengths", variant,
                 [&s](std::size_t k, Sink& sink) { v6_of<T>(sink) = std_trig::leg_lengths<T>(s.pose[k]); }});
}

template <typename T>
void add_dynamics(std::vector<Kernel>& out, const Pool& pool, const char* variant) {
  const States<T>& s = states_of<T>(pool);
  out.push_back({"inverse_dynamics", variant, [&s](std::size_t k, Sink& sink) {
                   std_trig::inverse_dynamics<T>(s.q[k], s.qd[k], s.qdd[k], v6_of<T>(sink), v3_of<T>(sink));
                 }});
}

}  // namespace

std::vector<Kernel> kinematics_std_trig_kernels(const Pool& pool) {
  std::vector<Kernel> out;
  add_kinematics<double>(out, pool, kGeneratedStdTrig);
  add_kinematics<float>(out, pool, kGeneratedStdTrigFloat);
  return out;
}

std::vector<Kernel> dynamics_std_trig_kernels(const Pool& pool) {
  std::vector<Kernel> out;
  add_dynamics<double>(out, pool, kGeneratedStdTrig);
  add_dynamics<float>(out, pool, kGeneratedStdTrigFloat);
  return out;
}

}  // namespace flightsim::bench
