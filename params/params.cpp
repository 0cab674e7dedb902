// Parameter files: defaults, the validating JSON reader and the writer (INTERFACE.md "Parameter file").
#include "params/params.h"

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <numbers>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "params/fields.h"
#include "params/hexagon.h"
#include "params/json_locator.h"
#include "params/params_checks.h"

namespace flightsim::params {
namespace {

using Json = nlohmann::ordered_json;

// Reads one parameter file; every error names `source` and the dotted key path of the culprit.
class Reader {
 public:
  explicit Reader(std::string_view source) : source_(source) {}

  [[noreturn]] void fail(const std::string& key, const std::string& reason) const {
    throw InputError(std::string(source_) + ": " + key + ": " + reason);
  }

  static std::string type_name(const Json& value) {
    return value.is_number() ? "number" : std::string(value.type_name());
  }

  void expect_object(const Json& value, const std::string& key) const {
    if (!value.is_object()) fail(key, "expected an object, got " + type_name(value));
  }

  // Unknown keys are errors (INTERFACE.md): a misspelt optional key must not silently fall back.
  void check_keys(const Json& object, const std::string& key, const std::vector<std::string>& allowed) const {
    for (const auto& item : object.items()) {
      bool known = false;
      std::string list;
      for (const std::string& name : allowed) {
        known = known || item.key() == name;
        list += (list.empty() ? "" : ", ") + name;
      }
      if (!known) fail(join(key, item.key()), "unknown key (expected one of " + list + ")");
    }
  }

  const Json& member(const Json& object, const std::string& key, const char* name) const {
    const auto found = object.find(name);
    if (found == object.end()) fail(join(key, name), "missing key");
    return *found;
  }

  double number(const Json& value, const std::string& key) const {
    if (!value.is_number()) fail(key, "expected a number, got " + type_name(value));
    const double x = value.get<double>();
    if (!std::isfinite(x)) fail(key, "not a finite number");
    return x;
  }

  /// `x` if it satisfies the field's rule (a number rule; arrays are checked as a whole).
  double checked(double x, const std::string& key, const Field& field) const {
    const std::string got = format_number(x) + (field.units.empty() ? "" : " " + std::string(field.units));
    if (field.rule == Rule::Positive && !(x > 0.0)) fail(key, "must be positive, got " + got);
    if (field.rule == Rule::NonNegative && x < 0.0) fail(key, "must not be negative, got " + got);
    if (field.rule == Rule::OpenAngle && !(x > 0.0 && x < std::numbers::pi))
      fail(key, "must lie strictly between 0 and π rad, got " + got);
    if (field.rule == Rule::AboveOne && !(x > 1.0)) fail(key, "must be greater than 1, got " + got);
    return x;
  }

  /// Reads and checks the values of `field` from `value`, into `out` (field.size numbers).
  void values(const Json& value, const Field& field, std::span<double> out) const {
    const std::string key(field.key);
    if (field.rule == Rule::Axis && field.shape != Shape::PointList) {
      axis(value, key, out);
    } else if (field.shape == Shape::Number) {
      out[0] = checked(number(value, key), key, field);
    } else if (field.shape == Shape::Array) {
      numbers(value, key, out);
    } else {
      const std::size_t count = out.size() / 3;
      if (!value.is_array() || value.size() != count) {
        fail(key, "expected an array of " + std::to_string(count) + " points [x, y, z], got " + shape_of(value));
      }
      for (std::size_t i = 0; i < count; ++i) {
        const std::string point_key = key + "[" + std::to_string(i) + "]";
        if (field.rule == Rule::Axis) {
          axis(value[i], point_key, out.subspan(3 * i, 3));
        } else {
          numbers(value[i], point_key, out.subspan(3 * i, 3));
        }
      }
    }
    if (field.rule == Rule::Inertia) {
      const std::string problem = inertia_problem({out[0], out[1], out[2], out[3], out[4], out[5]});
      if (!problem.empty()) fail(key, problem);
    }
  }

  /// out.size() finite numbers from the array `value`.
  void numbers(const Json& value, const std::string& key, std::span<double> out) const {
    if (!value.is_array() || value.size() != out.size()) {
      fail(key, "expected an array of " + std::to_string(out.size()) + " numbers, got " + shape_of(value));
    }
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = number(value[i], key + "[" + std::to_string(i) + "]");
  }

  /// A unit axis from "x", "y", "z" or a finite non-zero 3-vector (normalised).
  void axis(const Json& value, const std::string& key, std::span<double> out) const {
    if (value.is_string()) {
      const std::string name = value.get<std::string>();
      if (name != "x" && name != "y" && name != "z")
        fail(key, "expected \"x\", \"y\", \"z\" or [x, y, z], got \"" + name + "\"");
      for (std::size_t i = 0; i < 3; ++i) out[i] = name[0] - 'x' == static_cast<int>(i) ? 1.0 : 0.0;
      return;
    }
    numbers(value, key, out);
    const double norm = std::sqrt(out[0] * out[0] + out[1] * out[1] + out[2] * out[2]);
    if (!(norm > 0.0) || !std::isfinite(norm)) fail(key, "the axis must be a non-zero vector of finite length");
    // A vector normalised once (e.g. written by to_json_text) is kept as it is, so the round trip is exact.
    if (std::abs(norm - 1.0) > 4.0 * std::numeric_limits<double>::epsilon())
      for (double& x : out) x /= norm;
  }

  static std::string shape_of(const Json& value) {
    return value.is_array() ? std::to_string(value.size()) + " elements" : type_name(value);
  }

  static std::string join(const std::string& key, const std::string& name) {
    return key.empty() ? name : key + "." + name;
  }

 private:
  std::string_view source_;
};

/// The fields whose key lies directly in the section `section` ("" = top level), in table order.
std::vector<const Field*> fields_in(std::string_view section) {
  std::vector<const Field*> out;
  for (const Field& f : fields()) {
    const std::size_t dot = f.key.rfind('.');
    if (f.key.substr(0, dot == std::string_view::npos ? 0 : dot) == section) out.push_back(&f);
  }
  return out;
}

std::string_view member_name(const Field& field) {
  const std::size_t dot = field.key.rfind('.');
  return dot == std::string_view::npos ? field.key : field.key.substr(dot + 1);
}

/// Checks the keys of `object` (the section `section`): its fields, with the structural keys
/// `before` and `after` them in file order.
void check_section_keys(const Reader& r, const Json& object, const std::string& section,
                        std::initializer_list<const char*> before, std::initializer_list<const char*> after = {}) {
  std::vector<std::string> allowed(before.begin(), before.end());
  for (const Field* f : fields_in(section)) allowed.emplace_back(member_name(*f));
  allowed.insert(allowed.end(), after.begin(), after.end());
  r.check_keys(object, section, allowed);
}

/// Reads every field of the section `section` from `object` into `p`.
void read_section(const Reader& r, const Json& object, const std::string& section, Params& p) {
  for (const Field* f : fields_in(section)) {
    const std::string name(member_name(*f));
    if (f->optional && !object.contains(name)) continue;
    r.values(r.member(object, section, name.c_str()), *f, f->values(p));
  }
}

/// Reads the named fields of `section` from `object` (each required unless the field is optional).
void read_fields(const Reader& r, const Json& object, const std::string& section, Params& p,
                 std::initializer_list<std::string_view> names) {
  for (const std::string_view name : names) {
    const Field& f = field(name);
    const std::string member(member_name(f));
    if (f.optional && !object.contains(member)) continue;
    r.values(r.member(object, section, member.c_str()), f, f.values(p));
  }
}

void set_hexagon_hinges(Params& p) {
  const PlanarHexagon a = platform_hexagon(p.hexagon->n1, p.hexagon->m1);
  const PlanarHexagon b = base_hexagon(p.hexagon->n2, p.hexagon->m2);
  for (std::size_t i = 0; i < 6; ++i) {
    p.platform_hinges[i] = {a[i][0], a[i][1], 0.0};
    p.base_hinges[i] = {b[i][0], b[i][1], 0.0};
  }
}

void read_geometry(const Reader& r, const Json& root, Params& p) {
  const Json& g = r.member(root, "", "geometry");
  r.expect_object(g, "geometry");
  check_section_keys(r, g, "geometry", {});
  const bool hexagon = g.contains("n1") || g.contains("m1") || g.contains("n2") || g.contains("m2");
  const bool points = g.contains("base_hinges") || g.contains("platform_hinges");
  if (hexagon && points) {
    r.fail("geometry",
           "give either the hexagons (n1, m1, n2, m2) or the hinge points (base_hinges, "
           "platform_hinges), not both");
  }
  if (points) {
    read_fields(r, g, "geometry", p, {"base_hinges", "platform_hinges", "h"});
  } else {
    p.hexagon = Hexagon{};
    read_fields(r, g, "geometry", p, {"n1", "m1", "n2", "m2", "h"});
    set_hexagon_hinges(p);
  }
  // Either form may state the hinge mounting axes; absent ones keep the defaults of Params.
  read_fields(r, g, "geometry", p, {"base_hinge_axes", "platform_hinge_axes"});
  std::string problem = home_singularity_problem(p.base_hinges, p.platform_hinges, p.h);
  if (!problem.empty() && hexagon) problem += "; e.g. n1·n2 = m1·m2 makes the platform a scaled copy of the base";
  if (!problem.empty()) r.fail("geometry", problem);
}

void read_platform(const Reader& r, const Json& root, Params& p) {
  if (!root.contains("platform")) return;
  const Json& platform = root["platform"];
  r.expect_object(platform, "platform");
  check_section_keys(r, platform, "platform", {});
  p.platform = PlatformParams{};
  read_section(r, platform, "platform", p);
  if (!root.contains("gravity")) r.fail("gravity", "missing key (a file with a platform needs g0 for its dynamics)");
}

void read_ring(const Reader& r, const Json& ring, const std::string& key, std::size_t k, Params& p) {
  r.expect_object(ring, key);
  check_section_keys(r, ring, key, {"name"});
  const Json& name = r.member(ring, key, "name");
  if (!name.is_string()) r.fail(key + ".name", "expected a string, got " + Reader::type_name(name));
  if (name.get<std::string>().empty()) r.fail(key + ".name", "must not be empty");
  for (std::size_t j = 0; j < k; ++j) {
    if (p.rings[j].name == name.get<std::string>()) {
      r.fail(key + ".name", "\"" + name.get<std::string>() + "\" is already the name of ring " + std::to_string(j));
    }
  }
  p.rings.push_back(RingParams{name.get<std::string>(), {}, 0.0, {}, {}});
  p.rings.back().axis[k] = 1.0;  // default axes x, y, z by position (MODEL.md "General mechanisms")
  read_section(r, ring, key, p);
}

void read_turntable(const Reader& r, const Json& root, Params& p) {
  if (!root.contains("turntable")) return;
  const Json& turntable = root["turntable"];
  r.expect_object(turntable, "turntable");
  check_section_keys(r, turntable, "turntable", {}, {"rings"});
  read_section(r, turntable, "turntable", p);
  const Json& rings = r.member(turntable, "turntable", "rings");
  if (!rings.is_array() || rings.size() > kMaxRings) {
    const std::string got = rings.is_array() ? std::to_string(rings.size()) + " rings" : Reader::type_name(rings);
    r.fail("turntable.rings", "expected an array of 0 to 3 rings (outermost first), got " + got);
  }
  for (std::size_t k = 0; k < rings.size(); ++k)
    read_ring(r, rings[k], "turntable.rings[" + std::to_string(k) + "]", k, p);
}

/// The optional limits by their key in "limits", in file order.
struct OptionalLimit {
  const char* key;
  std::optional<double> LegLimits::*member;
};
constexpr std::array<OptionalLimit, 4> kOptionalLimits = {{{"base_joint_angle", &LegLimits::base_joint_angle},
                                                           {"platform_joint_angle", &LegLimits::platform_joint_angle},
                                                           {"leg_diameter", &LegLimits::leg_diameter},
                                                           {"max_condition", &LegLimits::max_condition}}};

void read_limits(const Reader& r, const Json& root, Params& p) {
  if (!root.contains("limits")) return;
  const Json& limits = root["limits"];
  r.expect_object(limits, "limits");
  check_section_keys(r, limits, "limits", {});
  p.limits = LegLimits{};
  // The optional limits the file states get a value to read into; the others stay unstated.
  for (const OptionalLimit& stated : kOptionalLimits)
    if (limits.contains(stated.key)) (*p.limits).*stated.member = 0.0;
  read_section(r, limits, "limits", p);
  if (!(p.limits->leg_min < p.limits->leg_max)) {
    r.fail("limits", "leg_min (" + format_number(p.limits->leg_min) + " m) must be less than leg_max (" +
                         format_number(p.limits->leg_max) + " m)");
  }
}

// 1-based line and column of a byte offset, for "not JSON" messages.
std::string position_text(std::string_view text, std::size_t byte) {
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

Json parse_json(std::string_view text, std::string_view source) {
  try {
    return Json::parse(text.begin(), text.end());
  } catch (const Json::parse_error& error) {
    // nlohmann's message reads "[json.exception.parse_error.101] parse error at ...: <reason>".
    const std::string what = error.what();
    const std::size_t colon = what.find(": ");
    const std::string reason = colon == std::string::npos ? what : what.substr(colon + 2);
    // error.byte is one past the offending character.
    const std::size_t at = error.byte > 0 ? error.byte - 1 : 0;
    throw InputError(std::string(source) + ": not JSON (" + position_text(text, at) + "): " + reason);
  } catch (const Json::out_of_range&) {
    // The only out_of_range the parser throws is a number too large for a double (error 406).
    throw InputError(std::string(source) + ": " + failing_value_path(text) +
                     ": not a finite number (it overflows a double)");
  }
}

// Puts every array that holds no object or array on one line ("inertia": [12.0, 12.0, ...]), as in
// INTERFACE.md's example; dump(2) would give one number per line.
std::string collapse_flat_arrays(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  bool in_string = false, escaped = false, in_flat_array = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      out += c;
      escaped = !escaped && c == '\\';
      in_string = escaped || c != '"';
      continue;
    }
    if (c == '"') in_string = true;
    if (c == '[') in_flat_array = text.find_first_of("[{]", i + 1) == text.find(']', i + 1);
    if (c == ']') in_flat_array = false;
    if (in_flat_array && (c == '\n' || c == ' ')) {
      if (c == ' ' && out.back() == ',') out += ' ';
      continue;
    }
    out += c;
  }
  return out;
}

}  // namespace

Params default_params() {
  // MODEL.md "Default parameters"; limits as in INTERFACE.md's example file.
  Params p;
  p.hexagon = Hexagon{0.90, 0.20, 1.30, 0.25};
  set_hexagon_hinges(p);
  p.h = 1.00;
  p.gravity = 9.80665;
  p.platform = PlatformParams{80.0, {12, 12, 22, 0, 0, 0}, {0, 0, 0}};
  p.center_offset = {0, 0, 0};
  p.rings = {{"outer", {1, 0, 0}, 40.0, {9, 7, 7, 0, 0, 0}, {0, 0, 0}},
             {"middle", {0, 1, 0}, 30.0, {6, 7, 6, 0, 0, 0}, {0, 0, 0}},
             {"inner", {0, 0, 1}, 100.0, {14, 14, 10, 0, 0, 0}, {0, 0, 0}}};
  p.limits = LegLimits{0.90, 1.40};
  return p;
}

Params with_hexagon(Params params, const Hexagon& sides) {
  params.hexagon = sides;
  set_hexagon_hinges(params);
  return params;
}

const PlatformParams& require_platform(const Params& params, std::string_view what) {
  if (!params.platform) {
    throw InputError(std::string(what) +
                     " needs the platform's mass and inertia: the parameter file has no "
                     "\"platform\" key (it describes kinematics only)");
  }
  return *params.platform;
}

Params parse_params(std::string_view json_text, std::string_view source) {
  const Json root = parse_json(json_text, source);
  const Reader r(source);
  if (!root.is_object()) r.fail("top level", "expected an object, got " + Reader::type_name(root));
  check_section_keys(r, root, "", {"geometry"}, {"platform", "turntable", "limits"});
  Params p;
  read_geometry(r, root, p);
  read_section(r, root, "", p);
  read_platform(r, root, p);
  read_turntable(r, root, p);
  read_limits(r, root, p);
  return p;
}

Params load_params_file(const std::string& path) {
  // An ifstream opens a folder without complaint and then reads nothing: say what is wrong instead.
  std::error_code ignored;
  if (std::filesystem::is_directory(path, ignored)) throw InputError(path + ": is a directory, not a parameter file");
  std::ifstream file(path, std::ios::binary);
  if (!file) throw InputError(path + ": cannot open the parameter file for reading");
  std::ostringstream text;
  text << file.rdbuf();
  if (file.bad()) throw InputError(path + ": error while reading the parameter file");
  return parse_params(text.str(), path);
}

std::string to_json_text(const Params& params) {
  const auto vector = [](const auto& values) { return Json(std::vector<double>(values.begin(), values.end())); };
  const auto point_list = [&vector](const std::array<Point3, 6>& points) {
    Json list = Json::array();
    for (const Point3& point : points) list.push_back(vector(point));
    return list;
  };
  const auto is_zero = [](const Point3& v) { return v[0] == 0.0 && v[1] == 0.0 && v[2] == 0.0; };
  Json root;
  if (params.hexagon) {
    const Hexagon& x = *params.hexagon;
    root["geometry"] = {{"n1", x.n1}, {"m1", x.m1}, {"n2", x.n2}, {"m2", x.m2}, {"h", params.h}};
  } else {
    root["geometry"] = {{"h", params.h},
                        {"base_hinges", point_list(params.base_hinges)},
                        {"platform_hinges", point_list(params.platform_hinges)}};
  }
  if (params.base_hinge_axes != kDefaultBaseHingeAxes)
    root["geometry"]["base_hinge_axes"] = point_list(params.base_hinge_axes);
  if (params.platform_hinge_axes != kDefaultPlatformHingeAxes)
    root["geometry"]["platform_hinge_axes"] = point_list(params.platform_hinge_axes);
  // A kinematics-only file needs no g0 (it may still state one).
  if (params.platform || params.gravity != 0.0) root["gravity"] = params.gravity;
  if (params.platform) {
    const PlatformParams& body = *params.platform;
    root["platform"] = {{"mass", body.mass}, {"inertia", vector(body.inertia)}};
    if (!is_zero(body.com_offset)) root["platform"]["com_offset"] = vector(body.com_offset);
  }
  if (!params.rings.empty() || !is_zero(params.center_offset)) {
    Json rings = Json::array();
    for (std::size_t k = 0; k < params.rings.size(); ++k) {
      const RingParams& ring = params.rings[k];
      Json entry = {{"name", ring.name}};
      Point3 default_axis{};
      default_axis[k] = 1.0;
      if (ring.axis != default_axis) entry["axis"] = vector(ring.axis);
      entry["mass"] = ring.mass;
      entry["inertia"] = vector(ring.inertia);
      if (!is_zero(ring.com_offset)) entry["com_offset"] = vector(ring.com_offset);
      rings.push_back(entry);
    }
    root["turntable"] = {{"center_offset", vector(params.center_offset)}, {"rings", rings}};
  }
  if (params.limits) {
    Json& limits = root["limits"] = {{"leg_min", params.limits->leg_min}, {"leg_max", params.limits->leg_max}};
    for (const OptionalLimit& stated : kOptionalLimits)
      if (const std::optional<double>& value = (*params.limits).*stated.member) limits[stated.key] = *value;
  }
  // nlohmann writes doubles with the shortest round-trip representation.
  return collapse_flat_arrays(root.dump(2)) + "\n";
}

}  // namespace flightsim::params
