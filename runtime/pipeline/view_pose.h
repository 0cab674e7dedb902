// Pipeline - `flightsim view`: the machine of a parameter file at one pose, as a 3-D check page
// (output/view_page.h in check mode: hinge numbers, frames and stroke limits drawn).
#pragma once

#include <string>

#include "runtime/engine/solver.h"
#include "runtime/motion/sampling.h"

namespace flightsim {

/// The options of `flightsim view`.
struct ViewPoseOptions {
  params::Vec6 pose = params::Vec6::Zero();        ///< q1..q6 (m, rad); the rings stand at 0
  std::string out_file = "view.html";              ///< its folder is created when missing
  std::string params_label = "built-in defaults";  ///< names the parameters on the page
};

/// The machine standing still at `pose` with its rings at 0: L from the solver's kinematics, F the
/// static leg forces that hold it there (inverse dynamics at rest), NaN for a kinematics-only file.
Sample pose_sample(const Solver& solver, const params::Vec6& pose);

/// Writes the check page of `sample` to options.out_file, atomically, creating its folder when missing. Throws
/// params::InputError when this binary has no viewer (FLIGHTSIM_VIEWER=OFF) or the file cannot be written.
void write_pose_page(const Solver& solver, const Sample& sample, const ViewPoseOptions& options);

}  // namespace flightsim
