// Output - the 3-D page's data and the page itself.
#include "runtime/output/view_page.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <nlohmann/json.hpp>

#include "runtime/io/output_file.h"
#include "runtime/output/float_pack.h"
#include "runtime/output/view_geometry.h"

namespace flightsim {
namespace {

using Json = nlohmann::ordered_json;

// A rate above the bound by rounding only (100.0000000001 Hz) must not halve the frames.
constexpr double kRateTolerance = 1e-9;

Json point(const params::Vec3& p) { return Json::array({p.x(), p.y(), p.z()}); }

Json points(const std::array<params::Vec3, 6>& ps) {
  Json list = Json::array();
  for (const auto& p : ps) list.push_back(point(p));
  return list;
}

Json body_json(const BodyShape& body) {
  if (body.kind == BodyShape::Kind::Platform) return Json{{"name", body.name}, {"kind", "platform"}};
  return Json{{"name", body.name},
              {"kind", "ring"},
              {"radius", body.radius},
              {"joint_axis", point(body.joint_axis)},
              {"across", point(body.across)}};
}

double stroke_margin(double length, const params::LegLimits& limits) {
  return std::min(length - limits.leg_min, limits.leg_max - length);
}

// The largest |F| and, with limits, the smallest stroke margin over every sample; non-finite values
// are skipped (the report counts them).
struct Extreme {
  double value = std::numeric_limits<double>::quiet_NaN();
  double score = -std::numeric_limits<double>::infinity();  // the larger, the worse
  int leg = 0;
  double t = 0.0;
  void offer(double candidate, double candidate_score, int leg_number, double time) {
    if (!std::isfinite(candidate) || !(candidate_score > score)) return;
    value = candidate;
    score = candidate_score;
    leg = leg_number;
    t = time;
  }
  Json json() const {
    if (std::isnan(value)) return nullptr;
    return Json{{"value", value}, {"leg", leg}, {"t", t}};
  }
};

Json worst_values(const Run& run, const std::optional<params::LegLimits>& limits) {
  Extreme force, margin;
  for (const Sample& s : run.samples) {
    for (int i = 0; i < 6; ++i) {
      force.offer(s.F[i], std::abs(s.F[i]), i + 1, s.t);
      if (limits) {
        const double m = stroke_margin(s.L[i], *limits);
        margin.offer(m, -m, i + 1, s.t);
      }
    }
  }
  return Json{{"force", force.json()}, {"stroke_margin", margin.json()}};
}

// The per-frame arrays, frame-major, as float_pack.h strings.
Json frame_arrays(const params::Params& params, const MachineShape& shape, const Run& run, std::size_t stride) {
  const std::size_t n = run.samples.size();
  std::vector<double> t, position, quaternion, hinges, lengths, forces, margins;
  std::size_t count = 0;
  for (std::size_t k = 0;; k = std::min(k + stride, n - 1)) {
    const Sample& s = run.samples[k];
    const MachineFrame frame = machine_frame(shape, s);
    t.push_back(s.t);
    for (const BodyPose& body : frame.bodies) {
      position.insert(position.end(), body.position.data(), body.position.data() + 3);
      const Eigen::Vector4d xyzw = body.rotation.coeffs();  // Eigen stores (x, y, z, w), as three.js
      quaternion.insert(quaternion.end(), xyzw.data(), xyzw.data() + 4);
    }
    for (const auto& p : frame.platform_hinges) hinges.insert(hinges.end(), p.data(), p.data() + 3);
    lengths.insert(lengths.end(), s.L.data(), s.L.data() + 6);
    forces.insert(forces.end(), s.F.data(), s.F.data() + 6);
    if (params.limits)
      for (int i = 0; i < 6; ++i) margins.push_back(stroke_margin(s.L[i], *params.limits));
    ++count;
    if (k == n - 1) break;
  }
  Json frames{{"count", count},
              {"t", float32_base64(t)},
              {"body_position", float32_base64(position)},
              {"body_quaternion", float32_base64(quaternion)},
              {"platform_hinges", float32_base64(hinges)},
              {"L", float32_base64(lengths)},
              {"F", float32_base64(forces)}};
  if (params.limits) frames["stroke_margin"] = float32_base64(margins);
  return frames;
}

Json machine_json(const params::Params& params, const MachineShape& shape) {
  Json bodies = Json::array();
  for (const BodyShape& body : shape.bodies) bodies.push_back(body_json(body));
  Json limits = nullptr;
  if (params.limits) limits = Json{{"leg_min", params.limits->leg_min}, {"leg_max", params.limits->leg_max}};
  return Json{{"base_hinges", points(shape.base_hinges)},
              {"platform_hinges", points(shape.platform_hinges)},
              {"bodies", bodies},
              {"limits", limits}};
}

}  // namespace

std::size_t view_frame_stride(std::size_t sample_count, double duration, const ViewPageOptions& options) {
  if (sample_count < 2 || !(duration > 0.0)) return 1;
  const double intervals = static_cast<double>(sample_count - 1);
  const double by_rate = std::ceil(intervals / duration / options.max_frame_rate * (1.0 - kRateTolerance));
  const double by_count = std::ceil(intervals / static_cast<double>(std::max<std::size_t>(options.max_frames, 2) - 1));
  return static_cast<std::size_t>(std::max({1.0, by_rate, by_count}));
}

std::string view_page_data(const params::Params& params, const Run& run, const ViewPageOptions& options) {
  const std::size_t n = run.samples.size();
  const std::size_t stride = view_frame_stride(n, run.samples.back().t - run.samples.front().t, options);
  Json data{{"format", "flightsim-view 1"},
            {"mode", options.mode == ViewMode::Replay ? "replay" : "check"},
            {"title", options.title},
            {"params", options.params_label}};
  const MachineShape shape = machine_shape(params);
  data.update(machine_json(params, shape));
  data["sample_count"] = n;
  data["stride"] = stride;
  data["frames"] = frame_arrays(params, shape, run, stride);
  data["worst"] = worst_values(run, params.limits);
  std::string text = data.dump();
  std::string safe;
  safe.reserve(text.size());
  for (const char c : text) {
    if (c == '<')
      safe += "\\u003c";  // only inside JSON strings, where the escape means the same character
    else
      safe += c;
  }
  return safe;
}

std::string view_page_html(const ViewerBundle& bundle, std::string_view data) {
  std::string page;
  page.reserve(bundle.before_data.size() + data.size() + bundle.after_data.size());
  page.append(bundle.before_data).append(data).append(bundle.after_data);
  return page;
}

void write_view_page(const std::filesystem::path& path, const ViewerBundle& bundle, const params::Params& params,
                     const Run& run, const ViewPageOptions& options) {
  const std::string page = view_page_html(bundle, view_page_data(params, run, options));
  write_file_atomically(path, [&page](std::ostream& out) { out << page; });
}

}  // namespace flightsim
