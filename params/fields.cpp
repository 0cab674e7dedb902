// The parameter table (INTERFACE.md "Parameter file", MODEL.md "Default parameters" and
// "General mechanisms").
#include "params/fields.h"

#include <array>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace flightsim::params {
namespace {

static_assert(sizeof(std::array<Point3, 6>) == 18 * sizeof(double), "hinge lists must be 18 contiguous doubles");

std::span<double> one(double& value) { return {&value, 1}; }
std::span<double> points(std::array<Point3, 6>& list) { return {list[0].data(), 18}; }

template <typename Section, typename Member>
std::span<double> in(std::optional<Section>& section, Member Section::*member) {
  if (!section) return {};
  auto& value = (*section).*member;
  if constexpr (std::is_same_v<std::remove_reference_t<decltype(value)>, double>) {
    return one(value);
  } else {
    return std::span<double>(value);
  }
}

/// An optional limit: its value when the file states it (the reader emplaces the stated ones first).
std::span<double> stated(std::optional<LegLimits>& limits, std::optional<double> LegLimits::*member) {
  if (!limits || !((*limits).*member)) return {};
  return one(*((*limits).*member));
}

template <std::size_t K, typename Member>
std::span<double> ring(Params& p, Member RingParams::*member) {
  if (p.rings.size() <= K) return {};
  auto& value = p.rings[K].*member;
  if constexpr (std::is_same_v<std::remove_reference_t<decltype(value)>, double>) {
    return one(value);
  } else {
    return std::span<double>(value);
  }
}

/// The four rows of ring K ("outer", "middle", "inner" by position).
#define FLIGHTSIM_RING_ROWS(K, NAME, KEY, LABEL)                                             \
  Field{NAME "_axis",                                                                        \
        KEY ".axis",                                                                         \
        3,                                                                                   \
        Shape::Array,                                                                        \
        Rule::Axis,                                                                          \
        true,                                                                                \
        "",                                                                                  \
        LABEL " axis in its carrier's frame (unit vector)",                                  \
        true,                                                                                \
        K,                                                                                   \
        [](Params& p) { return ring<K>(p, &RingParams::axis); }},                            \
      Field{NAME "_mass",                                                                    \
            KEY ".mass",                                                                     \
            1,                                                                               \
            Shape::Number,                                                                   \
            Rule::Positive,                                                                  \
            false,                                                                           \
            "kg",                                                                            \
            LABEL " mass (kg)",                                                              \
            true,                                                                            \
            K,                                                                               \
            [](Params& p) { return ring<K>(p, &RingParams::mass); }},                        \
      Field{NAME "_inertia",                                                                 \
            KEY ".inertia",                                                                  \
            6,                                                                               \
            Shape::Array,                                                                    \
            Rule::Inertia,                                                                   \
            false,                                                                           \
            "kg·m²",                                                                         \
            LABEL " inertia, [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] about its mass centre (kg m^2)", \
            true,                                                                            \
            K,                                                                               \
            [](Params& p) { return ring<K>(p, &RingParams::inertia); }},                     \
      Field {                                                                                \
    NAME "_com_offset", KEY ".com_offset", 3, Shape::Array, Rule::Finite, true, "m",         \
        LABEL " mass centre in its own frame, origin C (m)", true, K,                        \
        [](Params& p) { return ring<K>(p, &RingParams::com_offset); }                        \
  }

const std::array<Field, 32> kFields = {{
    {"n1", "geometry.n1", 1, Shape::Number, Rule::Positive, false, "m", "platform hexagon long side (m)", false, -1,
     [](Params& p) { return in(p.hexagon, &Hexagon::n1); }},
    {"m1", "geometry.m1", 1, Shape::Number, Rule::Positive, false, "m", "platform hexagon short side (m)", false, -1,
     [](Params& p) { return in(p.hexagon, &Hexagon::m1); }},
    {"n2", "geometry.n2", 1, Shape::Number, Rule::Positive, false, "m", "base hexagon long side (m)", false, -1,
     [](Params& p) { return in(p.hexagon, &Hexagon::n2); }},
    {"m2", "geometry.m2", 1, Shape::Number, Rule::Positive, false, "m", "base hexagon short side (m)", false, -1,
     [](Params& p) { return in(p.hexagon, &Hexagon::m2); }},
    {"h", "geometry.h", 1, Shape::Number, Rule::Positive, false, "m",
     "home height of the platform centre A above B (m)", true, -1, [](Params& p) { return one(p.h); }},
    {"base_hinges", "geometry.base_hinges", 18, Shape::PointList, Rule::Finite, false, "m",
     "base hinge points b_1..b_6 in B, x, y, z each (m)", true, -1, [](Params& p) { return points(p.base_hinges); }},
    {"platform_hinges", "geometry.platform_hinges", 18, Shape::PointList, Rule::Finite, false, "m",
     "platform hinge points a_1..a_6 in the platform frame, x, y, z each (m)", true, -1,
     [](Params& p) { return points(p.platform_hinges); }},
    {"base_hinge_axes", "geometry.base_hinge_axes", 18, Shape::PointList, Rule::Axis, true, "",
     "base hinge mounting axes n_b,1..n_b,6 in B (unit vectors; default +Z)", true, -1,
     [](Params& p) { return points(p.base_hinge_axes); }},
    {"platform_hinge_axes", "geometry.platform_hinge_axes", 18, Shape::PointList, Rule::Axis, true, "",
     "platform hinge mounting axes n_p,1..n_p,6 in the platform frame (unit vectors; default -Z)", true, -1,
     [](Params& p) { return points(p.platform_hinge_axes); }},
    {"gravity", "gravity", 1, Shape::Number, Rule::NonNegative, true, "m/s²",
     "gravitational acceleration g0 (m/s^2); gravity is (0, 0, -g0)", true, -1,
     [](Params& p) { return one(p.gravity); }},
    {"platform_mass", "platform.mass", 1, Shape::Number, Rule::Positive, false, "kg", "platform mass m0 (kg)", true, -1,
     [](Params& p) { return in(p.platform, &PlatformParams::mass); }},
    {"platform_inertia", "platform.inertia", 6, Shape::Array, Rule::Inertia, false, "kg·m²",
     "platform inertia, [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] about its mass centre (kg m^2)", true, -1,
     [](Params& p) { return in(p.platform, &PlatformParams::inertia); }},
    {"platform_com_offset", "platform.com_offset", 3, Shape::Array, Rule::Finite, true, "m",
     "platform mass centre c_0 in the platform frame, origin A (m)", true, -1,
     [](Params& p) { return in(p.platform, &PlatformParams::com_offset); }},
    {"center_offset", "turntable.center_offset", 3, Shape::Array, Rule::Finite, true, "m",
     "turntable centre C in the platform frame, d (m)", true, -1,
     [](Params& p) { return std::span<double>(p.center_offset); }},
    FLIGHTSIM_RING_ROWS(0, "outer", "turntable.rings[0]", "outer ring"),
    FLIGHTSIM_RING_ROWS(1, "middle", "turntable.rings[1]", "middle ring"),
    FLIGHTSIM_RING_ROWS(2, "inner", "turntable.rings[2]", "inner ring (cabin)"),
    {"leg_min", "limits.leg_min", 1, Shape::Number, Rule::Positive, false, "m",
     "shortest allowed leg length (m); read by workspace_margin only", true, -1,
     [](Params& p) { return in(p.limits, &LegLimits::leg_min); }},
    {"leg_max", "limits.leg_max", 1, Shape::Number, Rule::Positive, false, "m",
     "longest allowed leg length (m); read by workspace_margin only", true, -1,
     [](Params& p) { return in(p.limits, &LegLimits::leg_max); }},
    {"base_joint_angle", "limits.base_joint_angle", 1, Shape::Number, Rule::OpenAngle, true, "rad",
     "largest angle between a leg and its base hinge axis (rad; 0: not stated)", true, -1,
     [](Params& p) { return stated(p.limits, &LegLimits::base_joint_angle); }},
    {"platform_joint_angle", "limits.platform_joint_angle", 1, Shape::Number, Rule::OpenAngle, true, "rad",
     "largest angle between a leg and its platform hinge axis (rad; 0: not stated)", true, -1,
     [](Params& p) { return stated(p.limits, &LegLimits::platform_joint_angle); }},
    {"leg_diameter", "limits.leg_diameter", 1, Shape::Number, Rule::Positive, true, "m",
     "smallest allowed distance between the axes of two legs that share no hinge point (m; 0: not stated)", true, -1,
     [](Params& p) { return stated(p.limits, &LegLimits::leg_diameter); }},
    {"max_condition", "limits.max_condition", 1, Shape::Number, Rule::AboveOne, true, "",
     "largest allowed homogeneous condition number of the leg Jacobian (0: not stated)", true, -1,
     [](Params& p) { return stated(p.limits, &LegLimits::max_condition); }},
}};

#undef FLIGHTSIM_RING_ROWS

}  // namespace

std::span<const Field> fields() { return kFields; }

const Field& field(std::string_view name) {
  for (const Field& f : kFields)
    if (f.name == name) return f;
  throw std::invalid_argument("no parameter field named '" + std::string(name) + "'");
}

std::span<const double> values(const Params& params, std::string_view name) {
  // The accessor only locates the values; reading them through it leaves `params` unchanged.
  return field(name).values(const_cast<Params&>(params));
}

std::vector<const Field*> solver_fields(std::size_t ring_count) {
  std::vector<const Field*> out;
  for (const Field& f : kFields)
    if (f.solver_input && (f.ring < 0 || static_cast<std::size_t>(f.ring) < ring_count)) out.push_back(&f);
  return out;
}

}  // namespace flightsim::params
