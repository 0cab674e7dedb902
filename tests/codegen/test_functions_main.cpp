// Build-time generator of the emitted-code test header: codegen-test-functions OUT_DIR TEMPLATE_DIR
// writes OUT_DIR/flightsim_test/test_functions.hpp through the same codegen API as flightsim-codegen.
#include <exception>
#include <iostream>
#include <vector>

#include "codegen/test_functions.h"
#include "generator/codegen/output.h"
#include "generator/codegen/schedule.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: codegen-test-functions OUT_DIR TEMPLATE_DIR\n";
    return 2;
  }
  try {
    flightsim::sym::Graph graph;
    const std::vector<flightsim::codegen::FunctionSpec> specs = flightsim::codegen_test::test_function_specs(graph);
    const auto file = flightsim::codegen::emit_header(flightsim::codegen_test::test_functions_file(), specs,
                                                      flightsim::codegen::build_programs(graph, specs),
                                                      flightsim::codegen::load_templates(argv[2]));
    flightsim::codegen::write_if_changed(argv[1], {file});
  } catch (const std::exception& e) {
    std::cerr << "codegen-test-functions: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
