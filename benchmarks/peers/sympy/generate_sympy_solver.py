#!/usr/bin/python3
"""SymPy benchmark peer: derives MODEL.md's kinematics and coupled inverse dynamics with SymPy and
writes the same solver as a C++ header (sympy_solver.hpp) plus its operation counts (sympy_ops.json).

This plays a careful outside user of SymPy, not the project's generator: expressions are built with
Matrix, every rate is obtained by differentiation, `sympy.cse` runs over all outputs of one function at
once, and the C99 code printer writes the expressions. Run with Debian's /usr/bin/python3 (which has
python3-sympy), e.g. `generate_sympy_solver.py --out DIR [--params FILE]`.
"""

import time

START = time.perf_counter()  # before importing SymPy: the reported wall time covers the import too

import argparse  # noqa: E402
import json  # noqa: E402
import math  # noqa: E402
import os  # noqa: E402
import sys  # noqa: E402

import sympy as sp  # noqa: E402
from sympy.codegen.rewriting import create_expand_pow_optimization  # noqa: E402
from sympy.printing.c import C99CodePrinter  # noqa: E402

# MODEL.md "Default parameters", in INTERFACE.md's parameter-file layout; used when no file is given.
DEFAULT_PARAMS = {
    "geometry": {"n1": 0.90, "m1": 0.20, "n2": 1.30, "m2": 0.25, "h": 1.00},
    "gravity": 9.80665,
    "platform": {"mass": 80.0, "inertia": [12, 12, 22, 0, 0, 0]},
    "turntable": {
        "center_offset": [0, 0, 0],
        "rings": [
            {"name": "outer", "mass": 40.0, "inertia": [9, 7, 7, 0, 0, 0]},
            {"name": "middle", "mass": 30.0, "inertia": [6, 7, 6, 0, 0, 0]},
            {"name": "inner", "mass": 100.0, "inertia": [14, 14, 10, 0, 0, 0]},
        ],
    },
}

Q = sp.symbols("q1:10", real=True)
QD = sp.symbols("qd1:10", real=True)
QDD = sp.symbols("qdd1:10", real=True)
EX, EY, EZ = sp.Matrix([1, 0, 0]), sp.Matrix([0, 1, 0]), sp.Matrix([0, 0, 1])


# ---------------------------------------------------------------------------------------------
# Parameters: numbers baked into the expressions

def number(value):
    """Exact Integer for integral values (so zero inertia products vanish), else a double Float."""
    value = float(value)
    if value.is_integer():
        return sp.Integer(int(value))
    return sp.Float(value)


def inertia_tensor(entries):
    """[Ixx, Iyy, Izz, Ixy, Ixz, Iyz] (tensor entries, MODEL.md "Inverse dynamics") -> 3x3 Matrix."""
    xx, yy, zz, xy, xz, yz = (number(v) for v in entries)
    return sp.Matrix([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]])


def load_params(path):
    """The parameter dict of `path`, or MODEL.md's defaults when `path` is None."""
    if path is None:
        return DEFAULT_PARAMS
    with open(path, encoding="utf-8") as stream:
        return json.load(stream)


def hinge_points(geometry):
    """MODEL.md "Geometry" (eqs. 1-2, corrected): platform points a_i and base points b_i, z = 0."""
    n1, m1, n2, m2 = (float(geometry[key]) for key in ("n1", "m1", "n2", "m2"))
    k = math.sqrt(3.0) / 6.0
    a_xy = [(k * (2 * n1 + m1), m1 / 2), (k * (m1 - n1), (m1 + n1) / 2), (-k * (n1 + 2 * m1), n1 / 2),
            (-k * (n1 + 2 * m1), -n1 / 2), (k * (m1 - n1), -(m1 + n1) / 2), (k * (2 * n1 + m1), -m1 / 2)]
    b_xy = [(k * (n2 + 2 * m2), n2 / 2), (k * (n2 - m2), (m2 + n2) / 2), (-k * (2 * n2 + m2), m2 / 2),
            (-k * (2 * n2 + m2), -m2 / 2), (k * (n2 - m2), -(m2 + n2) / 2), (k * (n2 + 2 * m2), -n2 / 2)]
    def to_vec(xy):
        return sp.Matrix([number(xy[0]), number(xy[1]), 0])
    return [to_vec(xy) for xy in a_xy], [to_vec(xy) for xy in b_xy]


# ---------------------------------------------------------------------------------------------
# Rotations and time derivatives

def rot_x(t):
    c, s = sp.cos(t), sp.sin(t)
    return sp.Matrix([[1, 0, 0], [0, c, -s], [0, s, c]])


def rot_y(t):
    c, s = sp.cos(t), sp.sin(t)
    return sp.Matrix([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def rot_z(t):
    c, s = sp.cos(t), sp.sin(t)
    return sp.Matrix([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def time_derivative(expr):
    """d/dt by the chain rule, with q, q̇ functions of time: Σ ∂/∂q_j q̇_j + ∂/∂q̇_j q̈_j."""
    terms = [expr.diff(q) * qd for q, qd in zip(Q, QD)] + [expr.diff(qd) * qdd for qd, qdd in zip(QD, QDD)]
    total = terms[0]
    for term in terms[1:]:
        total = total + term
    return total


def vee(skew):
    """The vector w of a skew-symmetric matrix [w]x."""
    return sp.Matrix([skew[2, 1], skew[0, 2], skew[1, 0]])


def chain_angular_velocities(start_rotation, start_omega, factors):
    """Rotations R_k = R_{k-1} F_k and their angular velocities in B, [w_k]x = dR_k/dt R_k^T.

    Since dR_k/dt R_k^T = [w_{k-1}]x + R_{k-1} (dF_k/dt F_k^T) R_{k-1}^T, each factor's own angular
    velocity is derived by differentiating F_k (trigsimp turns its s^2 + c^2 into 1) and rotated into B;
    differentiating the whole product and simplifying it would be much slower and give the same result.
    """
    rotations, omegas = [], []
    rotation, omega = start_rotation, start_omega
    for factor in factors:
        relative = vee((time_derivative(factor) * factor.T).applyfunc(sp.trigsimp))
        omega = omega + rotation * relative
        rotation = rotation * factor
        rotations.append(rotation)
        omegas.append(omega)
    return rotations, omegas


# ---------------------------------------------------------------------------------------------
# The model (MODEL.md "Kinematics" and "Inverse dynamics")

def platform_position(params):
    """MODEL.md "Generalised coordinates": p = (q1, q2, h + q3) in B."""
    return sp.Matrix([Q[0], Q[1], number(params["geometry"]["h"]) + Q[2]])


def leg_vectors(params):
    """MODEL.md "Kinematics": l_i = p + R_P a_i - b_i, for i = 1..6; also R_P a_i."""
    a_points, b_points = hinge_points(params["geometry"])
    r_p = rot_x(Q[3]) * rot_y(Q[4]) * rot_z(Q[5])
    p = platform_position(params)
    arms = [r_p * a for a in a_points]
    return [p + arm - b for arm, b in zip(arms, b_points)], arms


def leg_lengths_exprs(params):
    """MODEL.md "Kinematics": L_i = |l_i| (eq. 8)."""
    legs, _ = leg_vectors(params)
    return [sp.sqrt(l.dot(l)) for l in legs]


def rate_of_angular_momentum(inertia, rotation, omega, alpha):
    """MODEL.md "Inverse dynamics": H_dot = J_w alpha + w x (J_w w), J_w = R J R^T."""
    j_world = rotation * inertia * rotation.T
    return j_world * alpha + omega.cross(j_world * omega)


def body_motion():
    """Rotations, angular velocities and accelerations (derived) of platform and rings 1..3."""
    platform_rotations, platform_omegas = chain_angular_velocities(
        sp.eye(3), sp.zeros(3, 1), [rot_x(Q[3]), rot_y(Q[4]), rot_z(Q[5])])
    r_p, omega_p = platform_rotations[-1], platform_omegas[-1]
    # MODEL.md: R_1 = R_P Rx(q7), R_2 = R_1 Ry(q8), R_3 = R_2 Rz(q9).
    ring_rotations, ring_omegas = chain_angular_velocities(
        r_p, omega_p, [rot_x(Q[6]), rot_y(Q[7]), rot_z(Q[8])])
    rotations = [r_p] + ring_rotations
    omegas = [omega_p] + ring_omegas
    alphas = [time_derivative(w) for w in omegas]
    return rotations, omegas, alphas


def inverse_dynamics_exprs(params):
    """MODEL.md "Inverse dynamics (Newton-Euler, coupled)": A (6x6, row-major), b (6), M1..M3."""
    legs, arms = leg_vectors(params)
    units = [l / sp.sqrt(l.dot(l)) for l in legs]
    matrix_a = sp.Matrix.hstack(*[sp.Matrix.vstack(s, arm.cross(s)) for s, arm in zip(units, arms)])

    rotations, omegas, alphas = body_motion()
    rings = params["turntable"]["rings"]
    inertias = [inertia_tensor(params["platform"]["inertia"])] + [inertia_tensor(r["inertia"]) for r in rings]
    h_dots = [rate_of_angular_momentum(j, r, w, a) for j, r, w, a in zip(inertias, rotations, omegas, alphas)]

    gravity = sp.Matrix([0, 0, -number(params["gravity"])])
    mass_p = number(params["platform"]["mass"])
    mass_r = number(sum(float(r["mass"]) for r in rings))
    p = platform_position(params)
    offset = rotations[0] * sp.Matrix([number(v) for v in params["turntable"].get("center_offset", [0, 0, 0])])
    centre = p + offset  # MODEL.md: c = p + R_P d
    p_acc = time_derivative(time_derivative(p))
    c_acc = time_derivative(time_derivative(centre))
    ring_force = mass_r * (c_acc - gravity)
    force = mass_p * (p_acc - gravity) + ring_force
    moment = h_dots[0] + h_dots[1] + h_dots[2] + h_dots[3] + offset.cross(ring_force)

    # MODEL.md: ring torques about their own joint axes R_P ex, R_1 ey, R_2 ez.
    m3 = (rotations[2] * EZ).dot(h_dots[3])
    m2 = (rotations[1] * EY).dot(h_dots[2] + h_dots[3])
    m1 = (rotations[0] * EX).dot(h_dots[1] + h_dots[2] + h_dots[3])
    return list(matrix_a), list(force) + list(moment), [m1, m2, m3]


def pose_functions(params):
    """Outputs of leg_lengths (6), leg_jacobian (36, row-major) and leg_rates (6) over q1..q6, q̇1..q̇6."""
    lengths = leg_lengths_exprs(params)
    jacobian = sp.Matrix(lengths).jacobian(sp.Matrix(Q[:6]))
    rates = [time_derivative(length) for length in lengths]  # MODEL.md: L_dot_i = dL_i/dt
    return lengths, list(jacobian), rates


# ---------------------------------------------------------------------------------------------
# CSE, operation counts and C++ text

# basic optimizations pull minus signs out of sums and factor common terms, which cse alone cannot
# see, at the price of some seconds; 'canonical' order is the one whose result does not depend on
# Python's hash seed, so the header is reproducible.
CSE_OPTIONS = {"optimizations": "basic", "order": "canonical"}
EXPAND_POW = create_expand_pow_optimization(3)


def eliminate(outputs):
    """sympy.cse over every output of one function at once; returns (replacements, reduced)."""
    return sp.cse(outputs, symbols=sp.numbered_symbols("x"), **CSE_OPTIONS)


def count_operations(replacements, reduced):
    """count_ops summed over replacements and reduced expressions, total and per operation."""
    exprs = [rhs for _, rhs in replacements] + list(reduced)
    visual = sum((sp.count_ops(e, visual=True) for e in exprs), sp.Integer(0))
    by_op = {}
    for term in sp.Add.make_args(visual):
        coeff, op = term.as_coeff_Mul()
        if op != 0:
            by_op[str(op)] = int(coeff)
    return {"total": int(sum(sp.count_ops(e) for e in exprs)), "by_op": dict(sorted(by_op.items()))}


def print_body(replacements, reduced, targets, indent="  "):
    """C++ statements: one const double per replacement, then target[i] = reduced[i]."""
    printer = C99CodePrinter()
    lines = [f"{indent}// Intermediates ({len(replacements)})"]
    for symbol, rhs in replacements:
        lines.append(f"{indent}const double {symbol} = {printer.doprint(EXPAND_POW(rhs))};")
    lines.append(f"{indent}// Outputs")
    for target, expr in zip(targets, reduced):
        lines.append(f"{indent}{target} = {printer.doprint(EXPAND_POW(expr))};")
    return lines


def unpack(vector_name, symbols, used):
    """`const double q1 = pose(0);` for every symbol the body uses (unused ones would warn)."""
    return [f"  const double {s} = {vector_name}({i});" for i, s in enumerate(symbols) if s in used]


def used_symbols(replacements, reduced):
    """Every symbol the CSE'd function reads."""
    used = set()
    for expr in [rhs for _, rhs in replacements] + list(reduced):
        used |= expr.free_symbols
    return used


# ---------------------------------------------------------------------------------------------
# The header

PREAMBLE = """\
// SymPy benchmark peer: MODEL.md's leg kinematics and coupled inverse dynamics, derived, CSE'd and
// printed by SymPy. Generated by benchmarks/peers/sympy/generate_sympy_solver.py. DO NOT EDIT.
// Parameters baked in: {params}. sympy.cse options: {options}.
#pragma once

#include <cmath>

#include <Eigen/Core>
#include <Eigen/LU>

namespace flightsim::peers::sympy {{

using Vec3 = Eigen::Matrix<double, 3, 1>;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Vec9 = Eigen::Matrix<double, 9, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

// The C99 printer writes unqualified math calls.
using std::cos;
using std::pow;
using std::sin;
using std::sqrt;
"""

FORWARD_KINEMATICS = """\
/// Platform pose q1..q6 (m, rad) whose leg lengths are `legs` (m): `steps` Newton-Raphson steps from
/// `guess` with leg_jacobian and a partial-pivoting LU. No convergence check: the caller judges.
inline Vec6 forward_kinematics(const Vec6& legs, const Vec6& guess, int steps) noexcept {
  Vec6 pose = guess;
  for (int step = 0; step < steps; ++step) {
    pose -= Eigen::PartialPivLU<Mat6>(leg_jacobian(pose)).solve(leg_lengths(pose) - legs);
  }
  return pose;
}
"""


def vector_targets(name, size):
    return [f"{name}({i})" for i in range(size)]


def matrix_targets(name, rows, cols):
    return [f"{name}({r}, {c})" for r in range(rows) for c in range(cols)]


def emit_function(doc, signature, unpacking, declarations, cse_result, targets, tail):
    """One inline function: doc, input unpacking, intermediates, outputs, then `tail` lines."""
    replacements, reduced = cse_result
    used = used_symbols(replacements, reduced)
    lines = [f"/// {line}" for line in doc] + [f"inline {signature} noexcept {{"]
    for vector_name, symbols in unpacking:
        lines += unpack(vector_name, symbols, used)
    lines += [f"  {d};" for d in declarations]
    lines += print_body(replacements, reduced, targets)
    lines += [f"  {t}" for t in tail] + ["}", ""]
    return lines


def build_functions(params, report):
    """Derives and CSE's every function; returns C++ lines and fills report[name] with op counts."""
    started = time.perf_counter()
    lengths, jacobian, rates = pose_functions(params)
    a_entries, b_entries, torques = inverse_dynamics_exprs(params)
    report["derivation_seconds"] = round(time.perf_counter() - started, 3)

    specs = [
        ("leg_lengths", lengths, ["Leg lengths L_i (m) at platform pose q1..q6 (m, rad)."],
         "Vec6 leg_lengths(const Vec6& pose)", [("pose", Q[:6])], ["Vec6 lengths"],
         vector_targets("lengths", 6), ["return lengths;"]),
        ("leg_jacobian", jacobian, ["Leg Jacobian dL_i/dq_j (m/m, m/rad) at platform pose q1..q6."],
         "Mat6 leg_jacobian(const Vec6& pose)", [("pose", Q[:6])], ["Mat6 jacobian"],
         matrix_targets("jacobian", 6, 6), ["return jacobian;"]),
        ("leg_rates", rates, ["Leg rates dL_i/dt (m/s) at pose q1..q6 moving at pose_rate (m/s, rad/s)."],
         "Vec6 leg_rates(const Vec6& pose, const Vec6& pose_rate)", [("pose", Q[:6]), ("pose_rate", QD[:6])],
         ["Vec6 rates"], vector_targets("rates", 6), ["return rates;"]),
        ("inverse_dynamics", a_entries + b_entries + torques,
         ["Coupled Newton-Euler inverse dynamics (MODEL.md): leg forces F (N, > 0 pushes the platform",
          "away from the base) and ring torques M (N m) for q, qd, qdd (m, rad; per s; per s^2).",
          "Solves A F = b with a partial-pivoting LU; A is singular only at singular poses."],
         "void inverse_dynamics(const Vec9& q, const Vec9& qd, const Vec9& qdd, Vec6& F, Vec3& M)",
         [("q", Q), ("qd", QD), ("qdd", QDD)], ["Mat6 a", "Vec6 b"],
         matrix_targets("a", 6, 6) + vector_targets("b", 6) + vector_targets("M", 3),
         ["F = Eigen::PartialPivLU<Mat6>(a).solve(b);"]),
    ]
    lines = []
    for name, outputs, doc, signature, unpacking, declarations, targets, tail in specs:
        started = time.perf_counter()
        cse_result = eliminate(outputs)
        counts = count_operations(*cse_result)
        counts["intermediates"] = len(cse_result[0])
        counts["cse_seconds"] = round(time.perf_counter() - started, 3)
        report["functions"][name] = counts
        doc = doc + [f"SymPy count_ops after cse: {counts['total']}."]
        lines += emit_function(doc, signature, unpacking, declarations, cse_result, targets, tail)
    return lines


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", required=True, help="directory for sympy_solver.hpp and sympy_ops.json")
    parser.add_argument("--params", help="parameter file (INTERFACE.md); default: MODEL.md's defaults")
    args = parser.parse_args(argv)
    params = load_params(args.params)

    report = {"sympy_version": sp.__version__, "cse_options": CSE_OPTIONS, "functions": {}}
    options = ", ".join(f"{k}={v!r}" for k, v in CSE_OPTIONS.items())
    params_note = os.path.basename(args.params) if args.params else "MODEL.md defaults"
    header = [PREAMBLE.format(params=params_note, options=options)]
    header += build_functions(params, report)
    header += [FORWARD_KINEMATICS, "}  // namespace flightsim::peers::sympy", ""]

    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, "sympy_solver.hpp"), "w", encoding="utf-8") as stream:
        stream.write("\n".join(header))
    report["wall_seconds"] = round(time.perf_counter() - START, 3)
    with open(os.path.join(args.out, "sympy_ops.json"), "w", encoding="utf-8") as stream:
        json.dump(report, stream, indent=2)
        stream.write("\n")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
