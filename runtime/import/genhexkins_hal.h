// Import - the joint coordinates of a LinuxCNC genhexkins machine, read from its HAL file.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "params/params.h"

namespace flightsim::import {

/// genhexkins' twelve strut ends in the HAL file's own length unit: base[i] is strut i's base joint in
/// the base (world) frame, platform[i] its platform joint in the platform frame (index i = N of the pin).
/// The joint axes (base-n.N in the base frame, platform-n.N in the platform frame; unitless, as written,
/// not normalised) are optional: a file sets all six of a body's axes or none.
struct GenhexkinsJoints {
  std::array<params::Point3, 6> base{};
  std::array<params::Point3, 6> platform{};
  std::optional<std::array<params::Point3, 6>> base_axes;
  std::optional<std::array<params::Point3, 6>> platform_axes;
};

/// Reads every `setp genhexkins.{base,platform,base-n,platform-n}.N.{x,y,z} VALUE` (or
/// `genhexkins.... = VALUE`) line of a HAL file's text, N = 0..5. Comments (# to the end of the line),
/// blank lines, other commands and the other genhexkins pins (tool-offset, screw-lead, ...) are ignored.
/// `source` (the file name) prefixes every message. Throws params::InputError naming the pin (and the
/// line) when one of the 36 joint coordinates is missing, a value is given twice or is not a finite
/// number, a body's joint axes are given only in part or one is the zero vector, or when one of these
/// pins has an index other than 0..5 or an axis other than x, y, z (a typo that would otherwise be
/// dropped silently).
GenhexkinsJoints read_genhexkins_hal(std::string_view text, std::string_view source);

/// Reads the HAL file at `path` (InputError naming it when it cannot be read) and parses it as above.
GenhexkinsJoints load_genhexkins_hal_file(const std::string& path);

}  // namespace flightsim::import
