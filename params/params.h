// Simulator parameters: the value type, MODEL.md's defaults and the validating JSON loader.
// The parameter file format is INTERFACE.md "Parameter file"; units are SI throughout.
#pragma once

#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace flightsim::params {

/// Invalid user input (parameter file, CLI argument, trajectory file): message names the culprit and why.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] in kg·m²: tensor entries about the mass centre, body frame (URDF sign,
/// so Ixy = −∫ x y dm is the tensor's own off-diagonal entry, not the product of inertia).
using InertiaEntries = std::array<double, 6>;

/// One turntable ring: its name ("outer", "middle" or "inner"), mass (kg) and inertia about C.
struct RingParams {
  std::string name;
  double mass = 0.0;
  InertiaEntries inertia{};
  bool operator==(const RingParams&) const = default;
};

/// Optional actuator stroke limits of every leg (m); leg_min < leg_max.
struct LegLimits {
  double leg_min = 0.0;
  double leg_max = 0.0;
  bool operator==(const LegLimits&) const = default;
};

/// Every value of a parameter file. A Params returned by default_params() or parse_params() is valid:
/// positive lengths and masses, g0 >= 0, physical inertias, a non-degenerate geometry.
struct Params {
  double n1 = 0, m1 = 0, n2 = 0, m2 = 0, h = 0;  ///< m: platform long/short side, base long/short side, home height
  double gravity = 0;                            ///< m/s² (g0; gravity is (0, 0, −g0) in B)
  double platform_mass = 0;                      ///< kg (m0)
  InertiaEntries platform_inertia{};             ///< J0 about A, platform frame
  std::array<double, 3> center_offset{};         ///< m, platform frame (d): turntable centre C = p + R_P d
  std::array<RingParams, 3> rings{};             ///< outer, middle, inner
  std::optional<LegLimits> limits;               ///< absent: no stroke limits
  bool operator==(const Params&) const = default;
};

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
