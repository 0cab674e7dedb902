// The solver facade the CLI and the simulation use: validated parameters plus a choice of engine.
#pragma once

#include <span>

#include "params/params.h"
#include "runtime/batch/options.h"
#include "runtime/engine/generated_engine.h"
#include "runtime/reference/fk_algorithms.h"
#include "runtime/reference/reference.h"

namespace flightsim {

/// Which implementation answers the queries: the generated solver or the hand-written reference.
enum class Engine { Generated, Reference };

/// Holds validated parameters and answers every query through the chosen engine. Units, conventions
/// and preconditions are those of the same-named functions in runtime/reference/reference.h.
class Solver {
 public:
  /// `params` must be valid (from params::default_params() or params::parse_params()). Throws
  /// params::InputError when `engine` is Generated and no generated solver for its ring count is built in.
  Solver(params::Params params, Engine engine);

  const params::Params& params() const;
  /// The same parameters resolved for the reference (ref::mechanism_of, computed once).
  const ref::Mechanism& mechanism() const;
  Engine engine() const;

  /// L (m) for a pose (q1..q6).
  params::Vec6 leg_lengths(const params::Vec6& pose) const;
  /// ∂L/∂(q1..q6).
  params::Mat6 leg_jacobian(const params::Vec6& pose) const;
  /// L̇ (m/s).
  params::Vec6 leg_rates(const params::Vec6& pose, const params::Vec6& pose_rate) const;
  /// L̈ (m/s²).
  params::Vec6 leg_accelerations(const params::Vec6& pose, const params::Vec6& pose_rate,
                                 const params::Vec6& pose_acc) const;
  /// Leg forces (N) and ring torques (N·m) producing q̈ (coupled model); q, q̇, q̈ of length 6 + n, M of n.
  params::Efforts inverse_dynamics(const params::VecQ& q, const params::VecQ& qd, const params::VecQ& qdd) const;
  /// q̈ (6 + n) under leg forces F (N) and ring torques M (N·m, n of them).
  params::VecQ forward_dynamics(const params::VecQ& q, const params::VecQ& qd, const params::Vec6& F,
                                const params::VecM& M) const;
  /// det W of the ring axes (as ref::gimbal_determinant) from this engine: 0 at the gimbal
  /// singularity, cos q8 for the default axes, 1 for n < 3.
  double gimbal_determinant(const params::VecQ& q) const;
  /// Pose from six leg lengths by Newton–Raphson from `guess` (a result value, never throws).
  ref::FkResult forward_kinematics(const params::Vec6& legs, const params::Vec6& guess, int max_iterations = 50,
                                   double tolerance = 1e-12) const;
  /// The machine's pose from six leg lengths: continuation from `guess` along the leg-length path,
  /// with the assembly-mode margins of the result (answered() says whether it is an answer).
  ref::MachineFkResult machine_forward_kinematics(const params::Vec6& legs, const params::Vec6& guess,
                                                  const ref::ContinuationLimits& limits = {}) const;
  /// This engine's L(q) and dL/dq.
  ref::LegModel leg_model() const;

  // Batches: the query above for every state of equal-length spans (throws std::invalid_argument
  // otherwise), with the same values as one call per state. The generated engine evaluates them on
  // SIMD lanes and options.threads threads (runtime/batch/); the reference engine state by state.
  void leg_lengths(std::span<const params::Vec6> poses, std::span<params::Vec6> lengths,
                   const batch::Options& options = {}) const;
  void leg_jacobian(std::span<const params::Vec6> poses, std::span<params::Mat6> jacobians,
                    const batch::Options& options = {}) const;
  void leg_rates(std::span<const params::Vec6> poses, std::span<const params::Vec6> pose_rates,
                 std::span<params::Vec6> leg_rates, const batch::Options& options = {}) const;
  void inverse_dynamics(std::span<const params::VecQ> q, std::span<const params::VecQ> qd,
                        std::span<const params::VecQ> qdd, std::span<params::Efforts> efforts,
                        const batch::Options& options = {}) const;

 private:
  params::Params params_;
  ref::Mechanism mechanism_;
  Engine engine_;
  generated_engine::BoundFunctions generated_;  ///< bound once (empty functions for the reference engine)
};

}  // namespace flightsim
