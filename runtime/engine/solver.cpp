// Solver facade: dispatches every query to the chosen engine.
#include "runtime/engine/solver.h"

#include <utility>

namespace flightsim {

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

}  // namespace flightsim
