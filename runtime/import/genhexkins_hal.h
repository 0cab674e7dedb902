// Import - the joint coordinates of a LinuxCNC genhexkins machine, read from its HAL file.
#pragma once

#include <array>
#include <string>
#include <string_view>

#include "params/params.h"

namespace flightsim::import {

/// genhexkins' twelve strut ends in the HAL file's own length unit: base[i] is strut i's base joint in
/// the base (world) frame, platform[i] its platform joint in the platform frame (index i = N of the pin).
struct GenhexkinsJoints {
  std::array<params::Point3, 6> base{};
  std::array<params::Point3, 6> platform{};
};

/// Reads every `setp genhexkins.{base,platform}.N.{x,y,z} VALUE` (or `genhexkins.... = VALUE`) line of
/// a HAL file's text, N = 0..5. Comments (# to the end of the line), blank lines, other commands and
/// the other genhexkins pins (tool-offset, base-n.N.x, ...) are ignored. `source` (the file name)
/// prefixes every message. Throws params::InputError naming the pin (and the line) when one of the 36
/// values is missing, given twice, not a finite number, or when a base/platform pin has an index other
/// than 0..5 or an axis other than x, y, z (a typo that would otherwise be dropped silently).
GenhexkinsJoints read_genhexkins_hal(std::string_view text, std::string_view source);

/// Reads the HAL file at `path` (InputError naming it when it cannot be read) and parses it as above.
GenhexkinsJoints load_genhexkins_hal_file(const std::string& path);

}  // namespace flightsim::import
