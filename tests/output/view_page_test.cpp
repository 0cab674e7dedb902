// Tests - the 3-D page's data (runtime/output/view_page.h): sizes, frame selection, and numbers equal
// to trajectory.csv's and to the reference's, read back from the JSON as the page reads them.
#include "runtime/output/view_page.h"

#include <cmath>
#include <sstream>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "params/params.h"
#include "runtime/motion/scenario.h"
#include "runtime/output/float_pack.h"
#include "runtime/output/trajectory_csv.h"
#include "runtime/output/view_geometry.h"
#include "runtime/reference/reference.h"
#include "support/csv_reader.h"
#include "support/float32_base64.h"

namespace flightsim {
namespace {

using Json = nlohmann::json;

// float32 round to nearest: within half an ulp, 2^-24 of the value's size.
constexpr double kFloat32HalfUlp = 0x1p-24;
// The CSV's L is the generated solver's, the hinge points the reference's: they agree to the rounding of
// a few dozen operations on metre-sized numbers.
constexpr double kSolverAgreement = 1e-12;  // m

Run paper_run(double duration, double rate) {
  const Solver solver(params::default_params(), Engine::Generated);
  return Run{sample_motion(solver, paper_motion, make_sample_grid(duration, rate)), {}};
}

std::vector<float> array_of(const Json& frames, const char* name) {
  return test::decode_float32_base64(frames.at(name).get<std::string>());
}

}  // namespace

TEST_CASE("float32_base64 packs little-endian float32 with base64 padding", "[view]") {
  CHECK(float32_base64(std::vector<double>{}).empty());
  CHECK(float32_base64(std::vector<double>{1.0}) == "AACAPw==");  // 0x3f800000, bytes 00 00 80 3f
  const std::vector<double> values{0.1, -2.5, 1e30, 3.0};
  const std::vector<float> back = test::decode_float32_base64(float32_base64(values));
  REQUIRE(back.size() == values.size());
  for (std::size_t i = 0; i < values.size(); ++i) CHECK(back[i] == static_cast<float>(values[i]));
}

TEST_CASE("The page keeps every sample up to 100 Hz and at most max_frames frames", "[view]") {
  const ViewPageOptions options;
  CHECK(view_frame_stride(5001, 50.0, options) == 1);    // the paper run at 100 Hz: every sample
  CHECK(view_frame_stride(50001, 50.0, options) == 10);  // at 1 kHz: every tenth
  CHECK(view_frame_stride(1, 0.0, options) == 1);        // one pose
  // 400 s at 100 Hz: 40001 samples, at most 12000 frames.
  const std::size_t stride = view_frame_stride(40001, 400.0, options);
  CHECK((40000 + stride - 1) / stride + 1 <= options.max_frames);
  CHECK((40000 + (stride - 1) - 1) / (stride - 1) + 1 > options.max_frames);
}

TEST_CASE("The page data holds each frame's L and F as in trajectory.csv, and legs that long", "[view]") {
  const params::Params params = params::default_params();
  const Run run = paper_run(2.0, 1000.0);  // 2001 samples: stride 10, frames 0, 10, ..., 2000
  const Json data = Json::parse(view_page_data(params, run, {ViewMode::Replay, "paper scenario", "defaults"}));
  CHECK(data.at("format") == "flightsim-view 1");
  CHECK(data.at("mode") == "replay");
  REQUIRE(data.at("stride") == 10);
  const Json& frames = data.at("frames");
  const std::size_t count = frames.at("count").get<std::size_t>();
  REQUIRE(count == 201);
  const std::size_t bodies = data.at("bodies").size();
  REQUIRE(bodies == 4);  // platform and three rings
  CHECK(data.at("bodies")[3].at("name") == "inner ring");
  CHECK(data.at("bodies")[3].at("radius").get<double>() > 0.0);

  const std::vector<float> t = array_of(frames, "t"), position = array_of(frames, "body_position"),
                           rotation = array_of(frames, "body_quaternion"), hinges = array_of(frames, "platform_hinges"),
                           L = array_of(frames, "L"), F = array_of(frames, "F"),
                           margin = array_of(frames, "stroke_margin");
  REQUIRE(t.size() == count);
  REQUIRE(position.size() == 3 * bodies * count);
  REQUIRE(rotation.size() == 4 * bodies * count);
  REQUIRE(hinges.size() == 18 * count);
  REQUIRE(L.size() == 6 * count);
  REQUIRE(F.size() == 6 * count);
  REQUIRE(margin.size() == 6 * count);

  std::ostringstream csv;
  write_trajectory_csv(csv, run.samples);
  const test::CsvTable table = test::parse_csv(csv.str());
  const ref::Mechanism reference = ref::mechanism_of(params);
  for (std::size_t i = 0; i < count; ++i) {
    const std::size_t k = std::min(10 * i, run.samples.size() - 1);
    const std::vector<double>& row = table.rows[k];
    CHECK(t[i] == static_cast<float>(row[0]));
    for (std::size_t leg = 0; leg < 6; ++leg) {
      const double csv_L = row[static_cast<std::size_t>(kCsvColumnL - 1) + leg];
      CHECK(L[6 * i + leg] == static_cast<float>(csv_L));
      CHECK(F[6 * i + leg] == static_cast<float>(row[static_cast<std::size_t>(kCsvColumnF - 1) + leg]));
      const double limit_margin = std::min(csv_L - params.limits->leg_min, params.limits->leg_max - csv_L);
      CHECK(margin[6 * i + leg] == static_cast<float>(limit_margin));
      // The leg the page draws, from the base hinge to the upper end it is given, is L long.
      const params::Vec3 top(hinges[18 * i + 3 * leg], hinges[18 * i + 3 * leg + 1], hinges[18 * i + 3 * leg + 2]);
      CHECK(std::abs((top - reference.base_hinges[leg]).norm() - csv_L) <=
            kFloat32HalfUlp * top.norm() + kSolverAgreement);
    }
    // The platform body sits at p = (q1, q2, h + q3), its quaternion is R_P.
    const params::Vec6 pose(row.data() + kCsvColumnQ - 1);
    CHECK(position[3 * bodies * i + 2] == static_cast<float>(params.h + pose[2]));
    const Eigen::Quaterniond q(rotation[4 * bodies * i + 3], rotation[4 * bodies * i], rotation[4 * bodies * i + 1],
                               rotation[4 * bodies * i + 2]);
    CHECK((q.normalized().toRotationMatrix() - ref::platform_rotation(pose)).norm() <= 1e-6);
  }
  CHECK(t.back() == static_cast<float>(run.samples.back().t));  // the last sample is always a frame
}

TEST_CASE("The worst values are over every sample, not only the frames", "[view]") {
  const Run run = paper_run(2.0, 1000.0);
  const Json worst = Json::parse(view_page_data(params::default_params(), run, {}))["worst"];
  double largest = 0.0;
  for (const Sample& s : run.samples) largest = std::max(largest, s.F.cwiseAbs().maxCoeff());
  CHECK(std::abs(worst.at("force").at("value").get<double>()) == largest);
  CHECK(worst.at("stroke_margin").at("value").get<double>() > 0.0);
}

TEST_CASE("Without leg limits the page has no stroke margins", "[view]") {
  params::Params params = params::default_params();
  params.limits.reset();
  const Json data = Json::parse(view_page_data(params, paper_run(0.1, 100.0), {}));
  CHECK(data.at("limits").is_null());
  CHECK_FALSE(data.at("frames").contains("stroke_margin"));
  CHECK(data.at("worst").at("stroke_margin").is_null());
}

TEST_CASE("No text in the data can close the page's script element", "[view]") {
  const std::string data =
      view_page_data(params::default_params(), paper_run(0.1, 100.0), {ViewMode::Check, "x", "a</script><b>.json"});
  CHECK(data.find('<') == std::string::npos);
  CHECK(Json::parse(data).at("params") == "a</script><b>.json");
}

TEST_CASE("The page is the bundle around the data", "[view]") {
  const ViewerBundle bundle{"<html><script type=\"application/json\">", "</script></html>"};
  CHECK(view_page_html(bundle, "{}") == "<html><script type=\"application/json\">{}</script></html>");
}

}  // namespace flightsim
