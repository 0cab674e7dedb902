// The parameter table (INTERFACE.md "Parameter file", MODEL.md "Default parameters").
#include "params/fields.h"

#include <array>
#include <stdexcept>
#include <string>

namespace flightsim::params {
namespace {

std::span<double> one(double& value) { return {&value, 1}; }

std::span<double> limit(Params& p, double LegLimits::*member) {
  if (!p.limits) return {};
  return one((*p.limits).*member);
}

const std::array<Field, 17> kFields = {{
    {"n1", "geometry.n1", 1, Rule::Positive, false, "m", "platform hexagon long side (m)",
     [](Params& p) { return one(p.n1); }},
    {"m1", "geometry.m1", 1, Rule::Positive, false, "m", "platform hexagon short side (m)",
     [](Params& p) { return one(p.m1); }},
    {"n2", "geometry.n2", 1, Rule::Positive, false, "m", "base hexagon long side (m)",
     [](Params& p) { return one(p.n2); }},
    {"m2", "geometry.m2", 1, Rule::Positive, false, "m", "base hexagon short side (m)",
     [](Params& p) { return one(p.m2); }},
    {"h", "geometry.h", 1, Rule::Positive, false, "m", "home height of the platform centre A above B (m)",
     [](Params& p) { return one(p.h); }},
    {"gravity", "gravity", 1, Rule::NonNegative, false, "m/s²",
     "gravitational acceleration g0 (m/s^2); gravity is (0, 0, -g0)", [](Params& p) { return one(p.gravity); }},
    {"platform_mass", "platform.mass", 1, Rule::Positive, false, "kg", "platform mass m0 (kg)",
     [](Params& p) { return one(p.platform_mass); }},
    {"platform_inertia", "platform.inertia", 6, Rule::Inertia, false, "kg·m²",
     "platform inertia about A, [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] (kg m^2)",
     [](Params& p) { return std::span<double>(p.platform_inertia); }},
    {"center_offset", "turntable.center_offset", 3, Rule::Finite, true, "m",
     "turntable centre C in the platform frame, d (m)", [](Params& p) { return std::span<double>(p.center_offset); }},
    {"outer_mass", "turntable.rings[0].mass", 1, Rule::Positive, false, "kg", "outer ring mass (kg)",
     [](Params& p) { return one(p.rings[0].mass); }},
    {"outer_inertia", "turntable.rings[0].inertia", 6, Rule::Inertia, false, "kg·m²",
     "outer ring inertia about C, [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] (kg m^2)",
     [](Params& p) { return std::span<double>(p.rings[0].inertia); }},
    {"middle_mass", "turntable.rings[1].mass", 1, Rule::Positive, false, "kg", "middle ring mass (kg)",
     [](Params& p) { return one(p.rings[1].mass); }},
    {"middle_inertia", "turntable.rings[1].inertia", 6, Rule::Inertia, false, "kg·m²",
     "middle ring inertia about C, [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] (kg m^2)",
     [](Params& p) { return std::span<double>(p.rings[1].inertia); }},
    {"inner_mass", "turntable.rings[2].mass", 1, Rule::Positive, false, "kg", "inner ring (cabin) mass (kg)",
     [](Params& p) { return one(p.rings[2].mass); }},
    {"inner_inertia", "turntable.rings[2].inertia", 6, Rule::Inertia, false, "kg·m²",
     "inner ring inertia about C, [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] (kg m^2)",
     [](Params& p) { return std::span<double>(p.rings[2].inertia); }},
    {"leg_min", "limits.leg_min", 1, Rule::Positive, false, "m",
     "shortest allowed leg length (m); not used by the solver functions",
     [](Params& p) { return limit(p, &LegLimits::leg_min); }},
    {"leg_max", "limits.leg_max", 1, Rule::Positive, false, "m",
     "longest allowed leg length (m); not used by the solver functions",
     [](Params& p) { return limit(p, &LegLimits::leg_max); }},
}};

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

}  // namespace flightsim::params
