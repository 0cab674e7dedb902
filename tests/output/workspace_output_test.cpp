// Tests - the workspace datasheet's outputs: workspace.json's keys and numbers, report.md's table and
// speed line, the figures' scripts and data (labelled axes, the limiting constraints named).
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "params/params.h"
#include "runtime/output/workspace_figures.h"
#include "runtime/output/workspace_json.h"
#include "runtime/output/workspace_report.h"
#include "runtime/workspace/datasheet.h"

namespace flightsim {
namespace {

struct Computed {
  workspace::PoseEvaluator evaluator{params::default_params()};
  workspace::DatasheetRequest request;
  workspace::Datasheet sheet;
  Computed() {
    request.resolution = 9;
    sheet = workspace::compute_datasheet(evaluator, request, {});
  }
};

const Computed& computed() {
  static const Computed c;
  return c;
}

TEST_CASE("workspace.json holds the excursions, both volumes and the speed", "[workspace][output]") {
  const Computed& c = computed();
  const auto j = nlohmann::json::parse(workspace_json(c.sheet, c.request, {"built-in defaults"}));
  for (int q = 1; q <= 6; ++q) {
    const auto& e = j.at("excursions").at("q" + std::to_string(q));
    CHECK(e.at("min").get<double>() == c.sheet.excursions[q - 1].min.value);
    CHECK(e.at("max").get<double>() == c.sheet.excursions[q - 1].max.value);
    CHECK(e.at("min_limit").get<std::string>() == c.sheet.excursions[q - 1].min.limit);
    CHECK(e.at("max_limit").get<std::string>() == c.sheet.excursions[q - 1].max.limit);
  }
  CHECK(j.at("translation_volume").get<double>() == c.sheet.translation.volume);
  CHECK(j.at("orientation_volume").get<double>() == c.sheet.orientation.volume);
  CHECK(j.at("translation_volume").get<double>() > 0);
  CHECK(j.at("translation_volume_error").get<double>() == c.sheet.translation.volume_error);
  CHECK(j.at("translation_workspace").at("unit") == "m^3");
  CHECK(j.at("orientation_workspace").at("coordinates") == nlohmann::json{"q4", "q5", "q6"});
  CHECK(j.at("orientation_workspace").at("worst_condition").get<double>() == c.sheet.orientation.worst_condition);
  CHECK(j.at("poses_evaluated").get<std::size_t>() == c.sheet.poses_evaluated);
  CHECK(j.at("poses_per_second").get<double>() > 0);
  CHECK(j.at("resolution") == 9);
}

TEST_CASE("report.md tabulates the excursions and states volumes, worst condition and speed", "[workspace][output]") {
  const Computed& c = computed();
  const std::string report = workspace_report(c.sheet, c.request, {"rig.json"});
  CHECK_THAT(report, Catch::Contains("parameters: rig.json"));
  CHECK_THAT(report, Catch::Contains("| q1 (m) | "));
  CHECK_THAT(report, Catch::Contains("| q6 (rad) | "));
  CHECK_THAT(report, Catch::Contains(c.sheet.excursions[2].max.limit));
  CHECK_THAT(report, Catch::Contains(" m³"));
  CHECK_THAT(report, Catch::Contains(" rad³"));
  CHECK_THAT(report, Catch::Contains("worst homogeneous condition number"));
  CHECK_THAT(report, Catch::Contains("poses/s"));
}

TEST_CASE("the slice figures label their axes with units and name the limiting constraints", "[workspace][output]") {
  const Computed& c = computed();
  const FigureFiles slices = translation_slices_figure(c.sheet, c.evaluator.limits(), {"built-in defaults"});
  CHECK(slices.name == "translation_slices");
  CHECK_THAT(slices.script, Catch::Contains("set xlabel 'q1 = x offset (m)'"));
  CHECK_THAT(slices.script, Catch::Contains("set ylabel 'q3 = z offset (m)'"));
  CHECK_THAT(slices.script, Catch::Contains("homogeneous condition number"));
  CHECK_THAT(slices.script, Catch::Contains("with image"));
  // The default machine's workspace ends at the leg strokes: some leg limit is named in the key.
  CHECK_THAT(slices.script, Catch::Contains("title 'leg "));
  const FigureFiles orientation = orientation_slice_figure(c.sheet, c.evaluator.limits(), {"built-in defaults"});
  CHECK_THAT(orientation.script, Catch::Contains("set xlabel 'q4 = roll (rad)'"));
  CHECK_THAT(orientation.script, Catch::Contains("set ylabel 'q5 = pitch (rad)'"));
}

TEST_CASE("the excursion chart has one bar per coordinate with both limits", "[workspace][output]") {
  const Computed& c = computed();
  const FigureFiles chart = excursions_figure(c.sheet, {"built-in defaults"});
  CHECK_THAT(chart.script, Catch::Contains("excursion from home (m)"));
  CHECK_THAT(chart.script, Catch::Contains("excursion from home (rad)"));
  for (int q = 0; q < 6; ++q) {
    CHECK_THAT(chart.data, Catch::Contains(" q" + std::to_string(q + 1) + " "));
    CHECK_THAT(chart.data, Catch::Contains('"' + c.sheet.excursions[q].max.limit + '"'));
  }
}

}  // namespace
}  // namespace flightsim
