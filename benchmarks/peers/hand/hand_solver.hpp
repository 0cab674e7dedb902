// Hand-written benchmark peer: the default machine of MODEL.md coded directly in fixed-size Eigen, as a
// competent engineer writes it without any generator. It is the yardstick for "is generating the code
// worth it": no symbolic differentiation, no common-subexpression pass, just the textbook recursions.
//
// Design choices (what such an engineer would do, and nothing more):
// - fixed-size Eigen types throughout, no dynamic allocation;
// - sin and cos of every angle computed once, rotations composed from them;
// - angular velocities and accelerations by the joint-chain recursion
//     omega_k = omega_{k-1} + u_k qd_k,   alpha_k = alpha_{k-1} + u_k qdd_k + omega_{k-1} x u_k qd_k
//   (u_k is the joint axis in B; it is fixed in the carrier, so its rate is omega_{k-1} x u_k),
//   used for the platform's X-Y-Z angles and for the three rings alike;
// - the 6x6 leg-force system solved with Eigen's PartialPivLU;
// - the machine's numbers as compile-time constants, inertias as full tensors and the turntable offset
//   d kept, so the code is the same for any value the parameter table could hold.
//
// Template on the scalar (float or double). Header-only; C++17.
#pragma once

#include <cmath>

#include <Eigen/Core>
#include <Eigen/LU>

namespace flightsim::peers::hand {

template <typename T>
using Vec3 = Eigen::Matrix<T, 3, 1>;
template <typename T>
using Vec6 = Eigen::Matrix<T, 6, 1>;
template <typename T>
using Vec9 = Eigen::Matrix<T, 9, 1>;
template <typename T>
using Mat3 = Eigen::Matrix<T, 3, 3>;
template <typename T>
using Mat6 = Eigen::Matrix<T, 6, 6>;

namespace machine {

// MODEL.md "Default parameters".
inline constexpr double kN1 = 0.90, kM1 = 0.20;  // platform long / short side (m)
inline constexpr double kN2 = 1.30, kM2 = 0.25;  // base long / short side (m)
inline constexpr double kHomeHeight = 1.00;      // h (m)
inline constexpr double kGravity = 9.80665;      // g0 (m/s^2)
inline constexpr double kPlatformMass = 80.0;
inline constexpr double kRingMass[3] = {40.0, 30.0, 100.0};  // outer, middle, inner
// [Ixx, Iyy, Izz, Ixy, Ixz, Iyz]: platform about A, rings about C, each in its own frame.
inline constexpr double kPlatformInertia[6] = {12, 12, 22, 0, 0, 0};
inline constexpr double kRingInertia[3][6] = {{9, 7, 7, 0, 0, 0}, {6, 7, 6, 0, 0, 0}, {14, 14, 10, 0, 0, 0}};
inline constexpr double kCentreOffset[3] = {0, 0, 0};  // d, platform frame (m)

// MODEL.md "Geometry": hinge points (x, y), z = 0; k = sqrt(3)/6.
inline constexpr double kK = 0.28867513459481288225;
inline constexpr double kPlatformPoints[6][2] = {
    {kK * (2 * kN1 + kM1), kM1 / 2},   {kK * (kM1 - kN1), (kM1 + kN1) / 2},  {-kK * (kN1 + 2 * kM1), kN1 / 2},
    {-kK * (kN1 + 2 * kM1), -kN1 / 2}, {kK * (kM1 - kN1), -(kM1 + kN1) / 2}, {kK * (2 * kN1 + kM1), -kM1 / 2}};
inline constexpr double kBasePoints[6][2] = {{kK * (kN2 + 2 * kM2), kN2 / 2},      {kK * (kN2 - kM2), (kM2 + kN2) / 2},
                                             {-kK * (2 * kN2 + kM2), kM2 / 2},     {-kK * (2 * kN2 + kM2), -kM2 / 2},
                                             {kK * (kN2 - kM2), -(kM2 + kN2) / 2}, {kK * (kN2 + 2 * kM2), -kN2 / 2}};

template <typename T>
Mat3<T> inertia_tensor(const double (&e)[6]) {
  Mat3<T> J;
  J << T(e[0]), T(e[3]), T(e[4]), T(e[3]), T(e[1]), T(e[5]), T(e[4]), T(e[5]), T(e[2]);
  return J;
}

}  // namespace machine

/// a x b, written out. Here and where 3-vectors fill a 6-vector, float code goes scalar by scalar:
/// otherwise GCC 12 reports Eigen's 4-float SSE loads from 3-float vectors under -Warray-bounds.
template <typename T>
Vec3<T> cross(const Vec3<T>& a, const Vec3<T>& b) {
  return Vec3<T>(a(1) * b(2) - a(2) * b(1), a(2) * b(0) - a(0) * b(2), a(0) * b(1) - a(1) * b(0));
}

/// sin and cos of one angle, each evaluated once.
template <typename T>
struct SinCos {
  T s, c;
  explicit SinCos(T angle) : s(std::sin(angle)), c(std::cos(angle)) {}
};

/// R_P = Rx(q4) Ry(q5) Rz(q6), multiplied out.
template <typename T>
Mat3<T> platform_rotation(const SinCos<T>& a, const SinCos<T>& b, const SinCos<T>& c) {
  Mat3<T> R;
  R << b.c * c.c, -b.c * c.s, b.s,                                           //
      a.c * c.s + a.s * b.s * c.c, a.c * c.c - a.s * b.s * c.s, -a.s * b.c,  //
      a.s * c.s - a.c * b.s * c.c, a.s * c.c + a.c * b.s * c.s, a.c * b.c;
  return R;
}

/// The leg vectors l_i (columns) and the platform points in B, r_i = R_P a_i.
template <typename T>
struct Legs {
  Mat3<T> R;                    ///< R_P
  Eigen::Matrix<T, 3, 6> r, l;  ///< R_P a_i and l_i
  Vec3<T> axis5, axis6;         ///< world axes of q5 and q6 (q4's is ex)
};

template <typename T>
Legs<T> legs_at(const Vec6<T>& pose) {
  const SinCos<T> a(pose(3)), b(pose(4)), c(pose(5));
  Legs<T> g;
  g.R = platform_rotation(a, b, c);
  const Vec3<T> p(pose(0), pose(1), T(machine::kHomeHeight) + pose(2));
  for (int i = 0; i < 6; ++i) {
    // a_i has z = 0: only the first two columns of R_P are needed.
    g.r.col(i) = g.R.col(0) * T(machine::kPlatformPoints[i][0]) + g.R.col(1) * T(machine::kPlatformPoints[i][1]);
    g.l.col(i) = p + g.r.col(i) - Vec3<T>(T(machine::kBasePoints[i][0]), T(machine::kBasePoints[i][1]), T(0));
  }
  g.axis5 = Vec3<T>(T(0), a.c, a.s);  // Rx(q4) ey
  g.axis6 = g.R.col(2);               // Rx(q4) Ry(q5) ez = R_P ez
  return g;
}

/// Row i of the leg Jacobian dL/dq: (s_i, (r_i x s_i) . [ex, axis5, axis6]).
template <typename T>
Mat6<T> jacobian_of(const Legs<T>& g, const Vec6<T>& lengths) {
  Mat6<T> J;
  for (int i = 0; i < 6; ++i) {
    const Vec3<T> s = g.l.col(i) / lengths(i);
    const Vec3<T> m = cross<T>(g.r.col(i), s);
    J.row(i) << s(0), s(1), s(2), m(0), m.dot(g.axis5), m.dot(g.axis6);
  }
  return J;
}

template <typename T>
Vec6<T> leg_lengths(const Vec6<T>& pose) {
  return legs_at(pose).l.colwise().norm().transpose();
}

template <typename T>
Mat6<T> leg_jacobian(const Vec6<T>& pose) {
  const Legs<T> g = legs_at(pose);
  return jacobian_of(g, g.l.colwise().norm().transpose().eval());
}

/// dL/dt = s_i . (pdot + omega_P x r_i) = s_i . pdot + (r_i x s_i) . omega_P.
template <typename T>
Vec6<T> leg_rates(const Vec6<T>& pose, const Vec6<T>& pose_rate) {
  const Legs<T> g = legs_at(pose);
  const Vec3<T> pdot = pose_rate.template head<3>();
  const Vec3<T> omega = Vec3<T>::UnitX() * pose_rate(3) + g.axis5 * pose_rate(4) + g.axis6 * pose_rate(5);
  Vec6<T> rates;
  for (int i = 0; i < 6; ++i) {
    const Vec3<T> s = g.l.col(i).normalized();
    rates(i) = s.dot(pdot) + cross<T>(g.r.col(i), s).dot(omega);
  }
  return rates;
}

/// `steps` Newton-Raphson steps on L(pose) = legs from `guess` (no convergence test, like the peers).
template <typename T>
Vec6<T> forward_kinematics(const Vec6<T>& legs, const Vec6<T>& guess, int steps) {
  Vec6<T> pose = guess;
  for (int k = 0; k < steps; ++k) {
    const Legs<T> g = legs_at(pose);
    const Vec6<T> lengths = g.l.colwise().norm().transpose();
    pose -= Eigen::PartialPivLU<Mat6<T>>(jacobian_of(g, lengths)).solve(lengths - legs);
  }
  return pose;
}

/// Angular velocity and acceleration of one body, both in B.
template <typename T>
struct Spin {
  Vec3<T> omega, alpha;
};

/// One more joint about the world axis u (fixed in the carrier whose spin is `carrier`).
template <typename T>
Spin<T> add_joint(const Spin<T>& carrier, const Vec3<T>& u, T qd, T qdd) {
  return {carrier.omega + u * qd, carrier.alpha + u * qdd + cross(carrier.omega, u) * qd};
}

/// dH/dt about the mass centre, J_w alpha + omega x (J_w omega), evaluated in the body frame.
template <typename T>
Vec3<T> angular_momentum_rate(const Mat3<T>& R, const Mat3<T>& J, const Spin<T>& spin) {
  const Vec3<T> w = R.transpose() * spin.omega;
  const Vec3<T> a = R.transpose() * spin.alpha;
  return R * (J * a + cross<T>(w, J * w));
}

/// Coupled Newton-Euler inverse dynamics (MODEL.md): leg forces F and ring torques M.
template <typename T>
void inverse_dynamics(const Vec9<T>& q, const Vec9<T>& qd, const Vec9<T>& qdd, Vec6<T>& F, Vec3<T>& M) {
  using machine::inertia_tensor;
  const SinCos<T> a(q(3)), b(q(4)), c(q(5)), r1(q(6)), r2(q(7)), r3(q(8));
  const Mat3<T> R = platform_rotation(a, b, c);
  Mat3<T> Rx, Ry, Rz;
  Rx << T(1), T(0), T(0), T(0), r1.c, -r1.s, T(0), r1.s, r1.c;
  Ry << r2.c, T(0), r2.s, T(0), T(1), T(0), -r2.s, T(0), r2.c;
  Rz << r3.c, -r3.s, T(0), r3.s, r3.c, T(0), T(0), T(0), T(1);
  const Mat3<T> R1 = R * Rx, R2 = R1 * Ry, R3 = R2 * Rz;

  // The platform's X-Y-Z angles, then the three rings, as one chain of joints.
  const Vec3<T> u7 = R.col(0), u8 = R1.col(1), u9 = R2.col(2);
  const Spin<T> base{Vec3<T>::Zero(), Vec3<T>::Zero()};
  const Spin<T> s4 = add_joint(base, Vec3<T>::UnitX().eval(), qd(3), qdd(3));
  const Spin<T> s5 = add_joint(s4, Vec3<T>(T(0), a.c, a.s), qd(4), qdd(4));
  const Spin<T> platform = add_joint(s5, R.col(2).eval(), qd(5), qdd(5));
  const Spin<T> outer = add_joint(platform, u7, qd(6), qdd(6));
  const Spin<T> middle = add_joint(outer, u8, qd(7), qdd(7));
  const Spin<T> inner = add_joint(middle, u9, qd(8), qdd(8));

  const Vec3<T> H0 = angular_momentum_rate(R, inertia_tensor<T>(machine::kPlatformInertia), platform);
  const Vec3<T> H1 = angular_momentum_rate(R1, inertia_tensor<T>(machine::kRingInertia[0]), outer);
  const Vec3<T> H2 = angular_momentum_rate(R2, inertia_tensor<T>(machine::kRingInertia[1]), middle);
  const Vec3<T> H3 = angular_momentum_rate(R3, inertia_tensor<T>(machine::kRingInertia[2]), inner);

  // Accelerations less gravity of A and of the turntable centre c = p + R_P d.
  const Vec3<T> g(T(0), T(0), T(-machine::kGravity));
  const Vec3<T> pdd_g = qdd.template head<3>() - g;
  const Vec3<T> d =
      R * Vec3<T>(T(machine::kCentreOffset[0]), T(machine::kCentreOffset[1]), T(machine::kCentreOffset[2]));
  const Vec3<T> cdd_g = pdd_g + cross(platform.alpha, d) + cross(platform.omega, cross(platform.omega, d));
  const T ring_mass = T(machine::kRingMass[0] + machine::kRingMass[1] + machine::kRingMass[2]);
  const Vec3<T> ring_force = ring_mass * cdd_g;

  // Sum F_i s_i = force, Sum F_i (r_i x s_i) = moment about A.
  const Vec3<T> p(q(0), q(1), T(machine::kHomeHeight) + q(2));
  Mat6<T> A;
  for (int i = 0; i < 6; ++i) {
    const Vec3<T> r = R.col(0) * T(machine::kPlatformPoints[i][0]) + R.col(1) * T(machine::kPlatformPoints[i][1]);
    const Vec3<T> s =
        (p + r - Vec3<T>(T(machine::kBasePoints[i][0]), T(machine::kBasePoints[i][1]), T(0))).normalized();
    const Vec3<T> m = cross(r, s);
    A.col(i) << s(0), s(1), s(2), m(0), m(1), m(2);  // scalar by scalar (see cross)
  }
  const Vec3<T> H123 = H1 + H2 + H3;
  const Vec3<T> force = T(machine::kPlatformMass) * pdd_g + ring_force;
  const Vec3<T> moment = H0 + H123 + cross(d, ring_force);
  Vec6<T> rhs;
  rhs << force(0), force(1), force(2), moment(0), moment(1), moment(2);
  F = Eigen::PartialPivLU<Mat6<T>>(A).solve(rhs);

  // Each motor carries the rings outboard of it; gravity has no moment about C.
  M << u7.dot(H123), u8.dot(H2 + H3), u9.dot(H3);
}

}  // namespace flightsim::peers::hand
