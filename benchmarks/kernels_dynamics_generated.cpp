// Benchmarks - dynamics kernels of the generated solvers: gen_default in double and float, and the
// parameterized gen with a runtime Params<double>.
#include "benchmarks/kernel.h"
#include "flightsim/default_solver.hpp"
#include "flightsim/solver.hpp"
#include "runtime/engine/generated_params.h"

namespace flightsim::bench {
namespace {

template <typename T>
void add_default_solver(std::vector<Kernel>& out, const Pool& pool, const char* variant) {
  const States<T>& s = states_of<T>(pool);
  out.push_back({"inverse_dynamics", variant, [&s](std::size_t k, Sink& sink) {
                   gen_default::inverse_dynamics<T>(s.q[k], s.qd[k], s.qdd[k], v6_of<T>(sink), v3_of<T>(sink));
                 }});
  out.push_back({"forward_dynamics", variant, [&s](std::size_t k, Sink& sink) {
                   v9_of<T>(sink) = gen_default::forward_dynamics<T>(s.q[k], s.qd[k], s.forces[k], s.torques[k]);
                 }});
  out.push_back({"mass_matrix", variant,
                 [&s](std::size_t k, Sink& sink) { m9_of<T>(sink) = gen_default::mass_matrix<T>(s.q[k]); }});
}

void add_parameterized_solver(std::vector<Kernel>& out, const Pool& pool) {
  const States<double>& s = pool.d;
  const gen::Params<double> p = generated_engine::to_generated<double>(pool.params);
  out.push_back({"inverse_dynamics", kGeneratedParam, [&s, p](std::size_t k, Sink& sink) {
                   gen::inverse_dynamics(p, s.q[k], s.qd[k], s.qdd[k], sink.v6, sink.v3);
                 }});
  out.push_back({"forward_dynamics", kGeneratedParam, [&s, p](std::size_t k, Sink& sink) {
                   sink.v9 = gen::forward_dynamics(p, s.q[k], s.qd[k], s.forces[k], s.torques[k]);
                 }});
  out.push_back(
      {"mass_matrix", kGeneratedParam, [&s, p](std::size_t k, Sink& sink) { sink.m9 = gen::mass_matrix(p, s.q[k]); }});
}

}  // namespace

std::vector<Kernel> dynamics_generated_kernels(const Pool& pool) {
  std::vector<Kernel> out;
  add_default_solver<double>(out, pool, kGenerated);
  add_default_solver<float>(out, pool, kGeneratedFloat);
  add_parameterized_solver(out, pool);
  return out;
}

}  // namespace flightsim::bench
