// Solver facade: dispatches every query to the chosen engine.
#include "runtime/engine/solver.h"

#include <initializer_list>
#include <stdexcept>
#include <string>
#include <utility>

namespace flightsim {
namespace {

// The reference engine's batch: the same check of the span lengths as the generated one's.
void require_equal_lengths(const char* query, std::initializer_list<std::size_t> lengths) {
  for (const std::size_t length : lengths)
    if (length != *lengths.begin())
      throw std::invalid_argument(std::string("Solver::") + query + ": batch spans of different lengths");
}

}  // namespace

Solver::Solver(params::Params params, Engine engine)
    : params_(std::move(params)), mechanism_(ref::mechanism_of(params_)), engine_(engine) {
  if (engine_ == Engine::Generated) generated_ = generated_engine::bind(params_);
}

const params::Params& Solver::params() const { return params_; }

const ref::Mechanism& Solver::mechanism() const { return mechanism_; }

Engine Solver::engine() const { return engine_; }

params::Vec6 Solver::leg_lengths(const params::Vec6& pose) const {
  return engine_ == Engine::Generated ? generated_.leg_lengths(pose) : ref::leg_lengths(mechanism_, pose);
}

params::Mat6 Solver::leg_jacobian(const params::Vec6& pose) const {
  return engine_ == Engine::Generated ? generated_.leg_jacobian(pose) : ref::leg_jacobian(mechanism_, pose);
}

params::Vec6 Solver::leg_rates(const params::Vec6& pose, const params::Vec6& pose_rate) const {
  return engine_ == Engine::Generated ? generated_.leg_rates(pose, pose_rate)
                                      : ref::leg_rates(mechanism_, pose, pose_rate);
}

params::Vec6 Solver::leg_accelerations(const params::Vec6& pose, const params::Vec6& pose_rate,
                                       const params::Vec6& pose_acc) const {
  return engine_ == Engine::Generated ? generated_.leg_accelerations(pose, pose_rate, pose_acc)
                                      : ref::leg_accelerations(mechanism_, pose, pose_rate, pose_acc);
}

params::Efforts Solver::inverse_dynamics(const params::VecQ& q, const params::VecQ& qd, const params::VecQ& qdd) const {
  return engine_ == Engine::Generated ? generated_.inverse_dynamics(q, qd, qdd)
                                      : ref::inverse_dynamics(mechanism_, q, qd, qdd);
}

params::VecQ Solver::forward_dynamics(const params::VecQ& q, const params::VecQ& qd, const params::Vec6& F,
                                      const params::VecM& M) const {
  if (engine_ == Engine::Generated) return generated_.forward_dynamics(q, qd, F, M);
  return ref::forward_dynamics(mechanism_, q, qd, F, M);
}

double Solver::gimbal_determinant(const params::VecQ& q) const {
  return engine_ == Engine::Generated ? generated_.gimbal_determinant(q) : ref::gimbal_determinant(mechanism_, q);
}

ref::LegModel Solver::leg_model() const {
  return engine_ == Engine::Generated ? ref::LegModel{generated_.leg_lengths, generated_.leg_jacobian}
                                      : ref::reference_leg_model(mechanism_);
}

ref::FkResult Solver::forward_kinematics(const params::Vec6& legs, const params::Vec6& guess, int max_iterations,
                                         double tolerance) const {
  return ref::newton_forward_kinematics(leg_model(), legs, guess, max_iterations, tolerance);
}

ref::MachineFkResult Solver::machine_forward_kinematics(const params::Vec6& legs, const params::Vec6& guess,
                                                        const ref::ContinuationLimits& limits) const {
  return ref::machine_forward_kinematics(mechanism_, leg_model(), legs, guess, limits);
}

void Solver::leg_lengths(std::span<const params::Vec6> poses, std::span<params::Vec6> lengths,
                         const batch::Options& options) const {
  if (engine_ == Engine::Generated) return generated_.leg_lengths_batch(poses, lengths, options);
  require_equal_lengths("leg_lengths", {poses.size(), lengths.size()});
  for (std::size_t k = 0; k < poses.size(); ++k) lengths[k] = ref::leg_lengths(mechanism_, poses[k]);
}

void Solver::leg_jacobian(std::span<const params::Vec6> poses, std::span<params::Mat6> jacobians,
                          const batch::Options& options) const {
  if (engine_ == Engine::Generated) return generated_.leg_jacobian_batch(poses, jacobians, options);
  require_equal_lengths("leg_jacobian", {poses.size(), jacobians.size()});
  for (std::size_t k = 0; k < poses.size(); ++k) jacobians[k] = ref::leg_jacobian(mechanism_, poses[k]);
}

void Solver::leg_rates(std::span<const params::Vec6> poses, std::span<const params::Vec6> pose_rates,
                       std::span<params::Vec6> leg_rates, const batch::Options& options) const {
  if (engine_ == Engine::Generated) return generated_.leg_rates_batch(poses, pose_rates, leg_rates, options);
  require_equal_lengths("leg_rates", {poses.size(), pose_rates.size(), leg_rates.size()});
  for (std::size_t k = 0; k < poses.size(); ++k) leg_rates[k] = ref::leg_rates(mechanism_, poses[k], pose_rates[k]);
}

void Solver::inverse_dynamics(std::span<const params::VecQ> q, std::span<const params::VecQ> qd,
                              std::span<const params::VecQ> qdd, std::span<params::Efforts> efforts,
                              const batch::Options& options) const {
  if (engine_ == Engine::Generated) return generated_.inverse_dynamics_batch(q, qd, qdd, efforts, options);
  require_equal_lengths("inverse_dynamics", {q.size(), qd.size(), qdd.size(), efforts.size()});
  for (std::size_t k = 0; k < q.size(); ++k) efforts[k] = ref::inverse_dynamics(mechanism_, q[k], qd[k], qdd[k]);
}

}  // namespace flightsim
