// Benchmarks - builds the seeded state pool (see bench_pool.h).
#include "benchmarks/bench_pool.h"

#include <numbers>
#include <random>

#include "runtime/reference/reference.h"

namespace flightsim::bench {
namespace {

// Workspace bounds of the forward-kinematics convergence claim (generator/model/catalog.h).
constexpr double kMaxTranslationXY = 0.1;  // m
constexpr double kMaxHeave = 0.08;         // m
constexpr double kMaxTilt = 0.25;          // rad

template <int N>
Eigen::Matrix<float, N, 1> to_float(const Eigen::Matrix<double, N, 1>& v) {
  return v.template cast<float>();
}

template <typename T>
void reserve_all(States<T>& s, std::size_t size) {
  s.pose.reserve(size);
  s.pose_rate.reserve(size);
  s.legs.reserve(size);
  s.q.reserve(size);
  s.qd.reserve(size);
  s.qdd.reserve(size);
  s.forces.reserve(size);
  s.torques.reserve(size);
}

}  // namespace

Pool make_pool(const params::Params& params, std::size_t size, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi);
  std::normal_distribution<double> rate(0.0, 1.0);

  Pool pool{params, {}, {}};
  const ref::Mechanism mech = ref::mechanism_of(params);
  reserve_all(pool.d, size);
  reserve_all(pool.f, size);
  for (std::size_t k = 0; k < size; ++k) {
    params::Vec9 q, qd, qdd;
    q << kMaxTranslationXY * unit(rng), kMaxTranslationXY * unit(rng), kMaxHeave * unit(rng), kMaxTilt * unit(rng),
        kMaxTilt * unit(rng), kMaxTilt * unit(rng), angle(rng), angle(rng), angle(rng);
    for (int i = 0; i < 9; ++i) qd(i) = rate(rng);
    for (int i = 0; i < 9; ++i) qdd(i) = rate(rng);
    const params::Vec6 pose = q.head<6>();
    const params::Vec6 pose_rate = qd.head<6>();
    const params::Vec6 legs = ref::leg_lengths(mech, pose);
    const params::Efforts efforts = ref::inverse_dynamics(mech, q, qd, qdd);

    pool.d.pose.push_back(pose);
    pool.d.pose_rate.push_back(pose_rate);
    pool.d.legs.push_back(legs);
    pool.d.q.push_back(q);
    pool.d.qd.push_back(qd);
    pool.d.qdd.push_back(qdd);
    const params::Vec3 torques = efforts.M;  // the default machine: three rings
    pool.d.forces.push_back(efforts.F);
    pool.d.torques.push_back(torques);

    pool.f.pose.push_back(to_float(pose));
    pool.f.pose_rate.push_back(to_float(pose_rate));
    pool.f.legs.push_back(to_float(legs));
    pool.f.q.push_back(to_float(q));
    pool.f.qd.push_back(to_float(qd));
    pool.f.qdd.push_back(to_float(qdd));
    pool.f.forces.push_back(to_float(efforts.F));
    pool.f.torques.push_back(to_float(torques));
  }
  return pool;
}

}  // namespace flightsim::bench
