// Output - 3-D line data of the mechanism for gnuplot.
#include "runtime/output/mechanism_view.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <numbers>

#include <fmt/format.h>

#include "runtime/output/ring_drawing.h"
#include "runtime/reference/reference.h"

namespace flightsim {
namespace {

constexpr int kCircleSegments = 72;
constexpr std::array<const char*, kMechanismParts> kPartNames{"base",       "legs",        "platform",
                                                              "outer ring", "middle ring", "inner ring"};

class LineWriter {
 public:
  void point(const params::Vec3& p) {
    fmt::format_to(std::back_inserter(buffer_), "{:.6f} {:.6f} {:.6f}\n", p.x(), p.y(), p.z());
    extend(p);
  }
  void vector(const params::Vec3& from, const params::Vec3& delta) {
    fmt::format_to(std::back_inserter(buffer_), "{:.6f} {:.6f} {:.6f} {:.6f} {:.6f} {:.6f}\n", from.x(), from.y(),
                   from.z(), delta.x(), delta.y(), delta.z());
    extend(from);
    extend(from + delta);
  }
  // gnuplot separates data sets (`index`) by two blank lines.
  void begin_set(const std::string& comment) {
    fmt::format_to(std::back_inserter(buffer_), "{}# {}\n", first_ ? "" : "\n\n", comment);
    first_ = false;
  }
  MechanismData finish() { return {fmt::to_string(buffer_), box_}; }

 private:
  void extend(const params::Vec3& p) {
    box_.x_min = std::min(box_.x_min, p.x());
    box_.x_max = std::max(box_.x_max, p.x());
    box_.y_min = std::min(box_.y_min, p.y());
    box_.y_max = std::max(box_.y_max, p.y());
    box_.z_min = std::min(box_.z_min, p.z());
    box_.z_max = std::max(box_.z_max, p.z());
  }

  fmt::memory_buffer buffer_;
  bool first_ = true;
  ViewBox box_{1e300, -1e300, 1e300, -1e300, 1e300, -1e300};
};

void closed_polygon(LineWriter& w, const std::array<params::Vec3, 6>& points) {
  for (const auto& p : points) w.point(p);
  w.point(points.front());
}

void draw_instant(LineWriter& w, const ref::Mechanism& mech, const Sample& s) {
  const ref::BodyMotion motion = ref::body_motion(mech, s.q, s.qd, s.qdd);
  const params::Vec3 p(s.q[0], s.q[1], mech.h + s.q[2]);  // MODEL.md: p = (q1, q2, h + q3)
  const std::array<params::Vec3, 6>& base = mech.base_hinges;
  std::array<params::Vec3, 6> top;
  for (std::size_t i = 0; i < 6; ++i) top[i] = p + motion.bodies[0].rotation * mech.platform_hinges[i];
  const std::string when = fmt::format("t = {} s", s.t);
  w.begin_set(when + ": " + kPartNames[0]);
  closed_polygon(w, base);
  w.begin_set(when + ": " + kPartNames[1]);
  // One "x y z dx dy dz" line per leg, drawn `with vectors nohead`: as 2-point scans separated by blank
  // lines, splot would take the legs for a grid and also join their ends across scans.
  for (std::size_t i = 0; i < 6; ++i) w.vector(base[i], top[i] - base[i]);
  w.begin_set(when + ": " + kPartNames[2]);
  closed_polygon(w, top);
  for (std::size_t k = 0; k + 1 < motion.bodies.size() && k < 3; ++k) {
    w.begin_set(when + ": " + kPartNames[k + 3]);
    const params::Mat3& r = motion.bodies[k + 1].rotation;
    const params::Vec3 u = r * mech.rings[k].axis;
    const params::Vec3 v = r * ring_circle_across(mech.rings[k].axis);
    const double radius = drawn_ring_radius(k, mech.platform_hinges);
    for (int n = 0; n <= kCircleSegments; ++n) {
      const double angle = 2.0 * std::numbers::pi * n / kCircleSegments;
      w.point(motion.center + radius * (std::cos(angle) * u + std::sin(angle) * v));
    }
  }
}

}  // namespace

std::vector<std::size_t> mechanism_instants(std::size_t sample_count) {
  std::vector<std::size_t> instants;
  const double last = static_cast<double>(sample_count - 1);
  for (const double fraction : {0.125, 0.375, 0.625, 0.875}) {
    const auto k = static_cast<std::size_t>(std::lround(fraction * last));
    if (instants.empty() || instants.back() != k) instants.push_back(k);
  }
  return instants;
}

MechanismData mechanism_data(const params::Params& params, std::span<const Sample> samples,
                             std::span<const std::size_t> instants) {
  const ref::Mechanism mech = ref::mechanism_of(params);
  LineWriter writer;
  for (const std::size_t k : instants) draw_instant(writer, mech, samples[k]);
  return writer.finish();
}

}  // namespace flightsim
