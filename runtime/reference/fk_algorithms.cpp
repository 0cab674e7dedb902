// Newton–Raphson and leg-length continuation for forward kinematics (see fk_algorithms.h).
#include "runtime/reference/fk_algorithms.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/SVD>

namespace flightsim::ref {
namespace {

bool numerically_singular(const Mat6& jacobian) {
  const Eigen::JacobiSVD<Mat6> svd(jacobian);
  const auto& sigma = svd.singularValues();
  return !(sigma[5] > kFkSingularRatio * sigma[0]);
}

double max_error(const Vec6& lengths, const Vec6& target) { return (lengths - target).cwiseAbs().maxCoeff(); }

/// Newton steps from `start` towards leg lengths `target`, each required to shrink the residual by
/// `contraction`: the iterates stay on the solution branch through `start`, or the attempt fails.
struct Correction {
  Vec6 pose;
  int iterations = 0;
  double residual = 0;
  bool reached = false;
  bool singular = false;
};

Correction correct(const LegModel& model, const Vec6& target, const Vec6& start, const ContinuationLimits& limits,
                   int budget) {
  Correction c{start};
  c.residual = max_error(model.lengths(c.pose), target);
  for (;;) {
    c.reached = c.residual <= limits.tolerance;
    if (c.reached || !std::isfinite(c.residual) || c.iterations >= std::min(limits.corrector_iterations, budget)) {
      return c;
    }
    const Mat6 jacobian = model.jacobian(c.pose);
    if (numerically_singular(jacobian)) {
      c.singular = true;
      return c;
    }
    const Vec6 next = c.pose - jacobian.colPivHouseholderQr().solve(model.lengths(c.pose) - target);
    const double residual = max_error(model.lengths(next), target);
    ++c.iterations;
    if (std::isfinite(residual) && residual > limits.contraction * c.residual && residual > limits.tolerance) {
      return c;  // not contracting: the step may be heading for another branch
    }
    c.pose = next;
    c.residual = residual;
  }
}

}  // namespace

FkResult newton_forward_kinematics(const LegModel& model, const Vec6& legs, const Vec6& guess, int max_iterations,
                                   double tolerance) {
  FkResult result;
  result.pose = guess;
  for (;;) {
    const Vec6 error = model.lengths(result.pose) - legs;
    result.residual = error.cwiseAbs().maxCoeff();
    result.converged = result.residual <= tolerance;
    if (result.converged || !std::isfinite(result.residual) || result.iterations >= max_iterations) break;
    const Mat6 jacobian = model.jacobian(result.pose);
    if (numerically_singular(jacobian)) {
      result.singular = true;
      break;
    }
    result.pose -= jacobian.colPivHouseholderQr().solve(error);
    ++result.iterations;
  }
  return result;
}

FkResult continuation_forward_kinematics(const LegModel& model, const Vec6& legs, const Vec6& guess,
                                         const ContinuationLimits& limits) {
  FkResult result;
  result.pose = guess;
  const Vec6 start = model.lengths(guess);
  double reached = 0;  // fraction of the path from L(guess) to legs already followed
  double stretch = 1;  // fraction the next attempt tries to add
  bool last_failure_singular = false;
  bool overflow = !start.allFinite();
  while (!overflow && reached < 1 && stretch >= limits.min_fraction && result.iterations < limits.max_iterations) {
    const double fraction = std::min(1.0, reached + stretch);
    const Vec6 target = fraction == 1.0 ? legs : Vec6(start + fraction * (legs - start));
    const Correction c = correct(model, target, result.pose, limits, limits.max_iterations - result.iterations);
    result.iterations += c.iterations;
    overflow = !std::isfinite(c.residual);  // no shorter stretch makes sense of an overflow
    if (c.reached) {
      result.pose = c.pose;
      reached = fraction;
      stretch *= 2;
    } else if (!overflow) {
      last_failure_singular = c.singular;
      stretch /= 2;
    }
  }
  result.residual = max_error(model.lengths(result.pose), legs);
  result.converged = reached == 1 && result.residual <= limits.tolerance;
  result.singular = !result.converged && last_failure_singular;
  if (overflow) result.residual = std::numeric_limits<double>::infinity();
  return result;
}

MachineFkResult machine_forward_kinematics(const Mechanism& mech, const LegModel& model, const Vec6& legs,
                                           const Vec6& guess, const ContinuationLimits& limits) {
  MachineFkResult result{continuation_forward_kinematics(model, legs, guess, limits), {}};
  result.fk.pose = canonical_pose(result.fk.pose);
  result.margins = assembly_mode_margins(mech, result.fk.pose);
  return result;
}

}  // namespace flightsim::ref
