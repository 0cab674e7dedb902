// Contract test: flightsim/solver.hpp compiles alone (Eigen only) as C++14 with -Werror, no exceptions
// and no RTTI, and every function instantiates for float and double with default_params<T>().
#include "flightsim/solver.hpp"

namespace {

namespace gen = flightsim::gen;

/// 0 when every result at the home pose is finite, else the number of non-finite results.
template <typename T>
int non_finite_results() {
  const gen::Params<T> p = gen::default_params<T>();
  const gen::Vec<T, 6> pose = gen::Vec<T, 6>::Zero();
  const gen::Vec<T, 9> q = gen::Vec<T, 9>::Zero();
  gen::Vec<T, 6> f;
  gen::Vec<T, 3> m;
  gen::inverse_dynamics(p, q, q, q, f, m);
  int bad = 0;
  bad += gen::leg_lengths(p, pose).allFinite() ? 0 : 1;
  bad += gen::leg_jacobian(p, pose).allFinite() ? 0 : 1;
  bad += gen::leg_rates(p, pose, pose).allFinite() ? 0 : 1;
  bad += gen::leg_accelerations(p, pose, pose, pose).allFinite() ? 0 : 1;
  bad += gen::forward_kinematics(p, gen::leg_lengths(p, pose), pose).allFinite() ? 0 : 1;
  bad += f.allFinite() && m.allFinite() ? 0 : 1;
  bad += gen::forward_dynamics(p, q, q, f, m).allFinite() ? 0 : 1;
  bad += gen::mass_matrix(p, q).allFinite() ? 0 : 1;
  bad += gen::bias_forces(p, q, q).allFinite() ? 0 : 1;
  bad += gen::energy(p, q, q).allFinite() ? 0 : 1;
  return bad;
}

}  // namespace

int standalone_solver_probe();
int standalone_solver_probe() { return non_finite_results<float>() + non_finite_results<double>(); }
