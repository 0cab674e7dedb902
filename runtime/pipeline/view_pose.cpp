// Pipeline - the check page of one pose.
#include "runtime/pipeline/view_pose.h"

#include <limits>
#include <string>

#include <fmt/format.h>

#include "params/params.h"
#include "runtime/io/output_file.h"
#include "runtime/output/view_page.h"

namespace flightsim {

Sample pose_sample(const Solver& solver, const params::Vec6& pose) {
  MotionState state = MotionState::at_rest(solver.params().coordinate_count());
  state.q.head<6>() = pose;
  if (solver.params().platform) return evaluate_sample(solver, 0.0, state);
  // A kinematics-only file has no masses, so no forces: the page shows the geometry alone.
  const params::Efforts none{params::Vec6::Constant(std::numeric_limits<double>::quiet_NaN()),
                             params::VecM::Zero(static_cast<int>(solver.params().rings.size()))};
  return make_sample(solver, 0.0, state, none);
}

void write_pose_page(const Solver& solver, const Sample& sample, const ViewPoseOptions& options) {
  const std::optional<ViewerBundle> bundle = viewer_bundle();
  if (!bundle) throw params::InputError(std::string(kNoViewerMessage));
  const params::Vec6& q = options.pose;
  const std::string title =
      fmt::format("pose q1..q6 = ({}, {}, {} m; {}, {}, {} rad), rings at 0", q[0], q[1], q[2], q[3], q[4], q[5]);
  const ViewPageOptions page{ViewMode::Check, title, options.params_label};
  const std::filesystem::path file(options.out_file);
  if (file.has_parent_path()) ensure_output_directory(file.parent_path());
  write_view_page(file, *bundle, solver.params(), Run{{sample}, {}}, page);
}

}  // namespace flightsim
