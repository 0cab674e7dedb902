// Simulator parameters: the value type, MODEL.md's defaults and the validating JSON loader.
// The parameter file format is INTERFACE.md "Parameter file"; units are SI throughout.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace flightsim::params {

/// Invalid user input (parameter file, CLI argument, trajectory file): message names the culprit and why.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] in kg·m²: tensor entries about the mass centre, body frame (URDF sign,
/// so Ixy = −∫ x y dm is the tensor's own off-diagonal entry, not the product of inertia).
using InertiaEntries = std::array<double, 6>;

/// A point or direction in a body's frame (m, or a unit vector).
using Point3 = std::array<double, 3>;

/// The semi-regular hexagons of MODEL.md "Geometry" (m): platform long/short side n1, m1, base long/short
/// side n2, m2. A file gives either these or the hinge points themselves.
struct Hexagon {
  double n1 = 0, m1 = 0, n2 = 0, m2 = 0;
  bool operator==(const Hexagon&) const = default;
};

/// The platform as a rigid body: mass (kg), inertia about its mass centre in the platform frame and the
/// mass centre c_0 in the platform frame (m, origin A; MODEL.md "General mechanisms").
struct PlatformParams {
  double mass = 0.0;
  InertiaEntries inertia{};
  Point3 com_offset{};
  bool operator==(const PlatformParams&) const = default;
};

/// One turntable ring: its name, the unit axis u_k it turns about in its carrier's frame, mass (kg),
/// inertia about its mass centre in its own frame, and the mass centre c_k in its own frame (m, origin C).
struct RingParams {
  std::string name;
  Point3 axis{};
  double mass = 0.0;
  InertiaEntries inertia{};
  Point3 com_offset{};
  bool operator==(const RingParams&) const = default;
};

/// The most rings a turntable may have (outer, middle, inner).
inline constexpr std::size_t kMaxRings = 3;

/// The limits a parameter file states (MODEL.md "Workspace"): the actuator stroke of every leg (m,
/// leg_min < leg_max, always stated together) and the optional workspace limits; an absent optional
/// limit is not checked.
struct LegLimits {
  LegLimits() = default;
  /// Only the stroke stated (a constructor, so LegLimits{min, max} names no optional limit).
  LegLimits(double min, double max) : leg_min(min), leg_max(max) {}
  double leg_min = 0.0;
  double leg_max = 0.0;
  std::optional<double> base_joint_angle;      ///< rad in (0, π): largest angle between leg and base hinge axis
  std::optional<double> platform_joint_angle;  ///< rad in (0, π): the same at the platform hinge
  std::optional<double> leg_diameter;          ///< m > 0: smallest distance between the axes of two legs
  std::optional<double> max_condition;         ///< > 1: largest homogeneous condition number
  bool operator==(const LegLimits&) const = default;
};

/// Six copies of one hinge mounting axis.
inline constexpr std::array<Point3, 6> uniform_axes(const Point3& axis) { return {axis, axis, axis, axis, axis, axis}; }

/// The default hinge mounting axes (MODEL.md "Workspace"): +Z of B at the base, −Z of the platform frame.
inline constexpr std::array<Point3, 6> kDefaultBaseHingeAxes = uniform_axes({0.0, 0.0, 1.0});
inline constexpr std::array<Point3, 6> kDefaultPlatformHingeAxes = uniform_axes({0.0, 0.0, -1.0});

/// Every value of a parameter file. A Params returned by default_params() or parse_params() is valid:
/// positive lengths and masses, g0 >= 0, physical inertias, unit ring and hinge axes, 0..3 rings, limits
/// in their ranges, and a leg Jacobian that is regular at home.
struct Params {
  std::optional<Hexagon> hexagon;           ///< set when the file describes the hinges as hexagons
  std::array<Point3, 6> base_hinges{};      ///< b_i in B (m), leg i at index i−1; always set
  std::array<Point3, 6> platform_hinges{};  ///< a_i in the platform frame (m, origin A); always set
  std::array<Point3, 6> base_hinge_axes = kDefaultBaseHingeAxes;          ///< n_b,i in B (unit vectors); always set
  std::array<Point3, 6> platform_hinge_axes = kDefaultPlatformHingeAxes;  ///< n_p,i, platform frame (unit)
  double h = 0;                                                           ///< m: home height of A above B
  double gravity = 0;                                                     ///< m/s² (g0; gravity is (0, 0, −g0) in B)
  std::optional<PlatformParams> platform;  ///< absent: a kinematics-only file (no dynamics)
  Point3 center_offset{};                  ///< m, platform frame (d): turntable centre C = p + R_P d
  std::vector<RingParams> rings;           ///< 0..3 rings, outermost first
  std::optional<LegLimits> limits;         ///< absent: no stroke limits
  bool operator==(const Params&) const = default;

  /// Number of generalised coordinates, 6 + number of rings.
  int coordinate_count() const { return 6 + static_cast<int>(rings.size()); }
};

/// `params` with its hinge points replaced by those of the hexagons `sides` (MODEL.md "Geometry").
/// The result is valid if `params` was and the sides give a regular home pose (not checked here).
Params with_hexagon(Params params, const Hexagon& sides);

/// The platform body, or InputError naming the missing "platform" key for `what` (e.g. "id").
const PlatformParams& require_platform(const Params& params, std::string_view what);

/// MODEL.md "Default parameters", with leg limits 0.90 m / 1.40 m (INTERFACE.md example file).
Params default_params();

/// Parses and validates a parameter file's text. `source` (a file name or "<string>") prefixes every
/// error message. Throws InputError naming the key and the reason on any violation of INTERFACE.md.
Params parse_params(std::string_view json_text, std::string_view source);

/// Reads and parses the file at `path`. Throws InputError if it cannot be read or is invalid.
Params load_params_file(const std::string& path);

/// A valid parameter file holding `params` in INTERFACE.md's key order; numbers are written with
/// round-trip precision, so parse_params(to_json_text(p), ...) == p for every valid p.
std::string to_json_text(const Params& params);

}  // namespace flightsim::params
