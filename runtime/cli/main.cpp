// Entry point of the flightsim CLI; all logic lives in runtime/cli/app.cpp.
#include <iostream>

#include "runtime/cli/app.h"

int main(int argc, char** argv) { return flightsim::cli::run_cli(argc, argv, std::cout, std::cerr); }
