// Output - DIR/view.html: the 3-D page of a run (replay) or of one pose (a check of a parameter file).
//
// The page is the viewer's bundle (viewer/, three.js and the page code, built into the binary) around
// one JSON object of data, the "flightsim-view 1" format below. Everything the page places comes from
// the C++ side: per frame the bodies' poses, the upper leg ends, L, F and the stroke margins.
//
// Format: {"format", "mode": "replay" | "check", "title", "params", "base_hinges": [[x,y,z] × 6] (m, B),
// "platform_hinges": [[x,y,z] × 6] (m, platform frame), "bodies": [{"name", "kind": "platform" | "ring",
// "radius" (m), "joint_axis", "across" (unit vectors in the ring's frame spanning its circle)}]
// (platform, then 0..3 rings), "limits": {"leg_min", "leg_max"} | null, "sample_count", "stride",
// "frames": {"count", "t", "body_position", "body_quaternion", "platform_hinges", "L", "F",
// "stroke_margin"}, "worst": {"force", "stroke_margin"}}. Frame i is sample min(i·stride,
// sample_count−1), so the last sample is always a frame. Per-frame arrays are float32 base64
// (float_pack.h), frame-major: t [1], body_position [bodies × 3], body_quaternion [bodies × 4, (x, y, z, w), body to
// B], platform_hinges [6 × 3] (m, B), L, F (N), stroke_margin [6] (m, min(L − leg_min, leg_max − L); only with limits).
// "worst" is taken over every sample, not only the frames: {"value", "leg", "t"}.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

#include "params/params.h"
#include "runtime/motion/run.h"
#include "runtime/output/viewer_bundle.h"

namespace flightsim {

enum class ViewMode { Replay, Check };

struct ViewPageOptions {
  ViewMode mode = ViewMode::Replay;
  std::string title;         ///< what was run, e.g. "paper scenario"
  std::string params_label;  ///< the parameter file, or "built-in defaults"
  /// The page keeps at most this many frames per second of motion: a 60 Hz screen shows no more.
  double max_frame_rate = 100.0;
  /// And at most this many frames in all (a 4.3 MB page with the default machine).
  std::size_t max_frames = 12'000;
};

/// Samples per frame: the smallest whole number keeping both of the options' bounds, for
/// `sample_count` samples over `duration` s (>= 1).
std::size_t view_frame_stride(std::size_t sample_count, double duration, const ViewPageOptions& options);

/// The page's JSON data for `run` (at least one sample), '<' written as \u003c so that no text of the
/// data can close the page's <script> element.
std::string view_page_data(const params::Params& params, const Run& run, const ViewPageOptions& options);

/// The whole page: the bundle around `data`.
std::string view_page_html(const ViewerBundle& bundle, std::string_view data);

/// Writes the page of `run` to `path` atomically (io/output_file.h).
void write_view_page(const std::filesystem::path& path, const ViewerBundle& bundle, const params::Params& params,
                     const Run& run, const ViewPageOptions& options);

}  // namespace flightsim
