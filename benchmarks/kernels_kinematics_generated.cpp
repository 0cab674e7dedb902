// Benchmarks - kinematics kernels of the generated solvers: gen_default in double and float, and the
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
  out.push_back({"leg_lengths", variant,
                 [&s](std::size_t k, Sink& sink) { v6_of<T>(sink) = gen_default::leg_lengths<T>(s.pose[k]); }});
  out.push_back({"leg_jacobian", variant,
                 [&s](std::size_t k, Sink& sink) { m6_of<T>(sink) = gen_default::leg_jacobian<T>(s.pose[k]); }});
  out.push_back({"leg_rates", variant, [&s](std::size_t k, Sink& sink) {
                   v6_of<T>(sink) = gen_default::leg_rates<T>(s.pose[k], s.pose_rate[k]);
                 }});
  // The generated solver takes a fixed number of Newton steps (kForwardKinematicsSteps) from the guess.
  out.push_back({"forward_kinematics", variant, [&s](std::size_t k, Sink& sink) {
                   v6_of<T>(sink) = gen_default::forward_kinematics<T>(s.legs[k], Vec6T<T>::Zero());
                 }});
}

void add_parameterized_solver(std::vector<Kernel>& out, const Pool& pool) {
  const States<double>& s = pool.d;
  const gen::Params<double> p = generated_engine::to_generated<double>(pool.params);
  out.push_back({"leg_lengths", kGeneratedParam,
                 [&s, p](std::size_t k, Sink& sink) { sink.v6 = gen::leg_lengths(p, s.pose[k]); }});
  out.push_back({"leg_jacobian", kGeneratedParam,
                 [&s, p](std::size_t k, Sink& sink) { sink.m6 = gen::leg_jacobian(p, s.pose[k]); }});
  out.push_back({"leg_rates", kGeneratedParam,
                 [&s, p](std::size_t k, Sink& sink) { sink.v6 = gen::leg_rates(p, s.pose[k], s.pose_rate[k]); }});
  out.push_back({"forward_kinematics", kGeneratedParam, [&s, p](std::size_t k, Sink& sink) {
                   sink.v6 = gen::forward_kinematics<double>(p, s.legs[k], Vec6T<double>::Zero());
                 }});
}

}  // namespace

std::vector<Kernel> kinematics_generated_kernels(const Pool& pool) {
  std::vector<Kernel> out;
  add_default_solver<double>(out, pool, kGenerated);
  add_default_solver<float>(out, pool, kGeneratedFloat);
  add_parameterized_solver(out, pool);
  return out;
}

}  // namespace flightsim::bench
