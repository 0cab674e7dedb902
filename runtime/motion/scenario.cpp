// Motion - the built-in paper and spin motions (see scenario.h for both profiles).
#include "runtime/motion/scenario.h"

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "params/params.h"

namespace flightsim {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kSlowOmega = kPi / 25.0;  // rad/s, platform sines (MODEL.md: sin(πt/25))
constexpr double kFastOmega = kPi / 2.0;   // rad/s, ring sines (MODEL.md: sin(πt/2))

// MODEL.md "The paper's scenario": amplitudes of q1..q9 (m, rad) and the frequency of each.
constexpr std::array<double, 9> kPaperAmplitude{0.080, 0.040, 0.060, 0.1, 0.2, 0.0, 0.5, 0.5, 0.3};
constexpr std::array<double, 9> kPaperOmega{kSlowOmega, kSlowOmega, kSlowOmega, kSlowOmega, kSlowOmega,
                                            kSlowOmega, kFastOmega, kFastOmega, kFastOmega};

struct Waypoint {
  double t;      // s
  double value;  // m or rad
};
using Track = std::vector<Waypoint>;  // times strictly increasing

constexpr double kTurn = 2.0 * kPi;
constexpr double kNearSingular = 85.0 * kPi / 180.0;  // rad: close to, not at, q8 = 90°
constexpr double kMiddleSwing = -40.0 * kPi / 180.0;  // rad

// The table in scenario.h, one track per coordinate; a coordinate with one waypoint stays constant.
std::array<Track, 9> spin_tracks() {
  return {
      Track{{0, 0}, {36, 0}, {42, 0.06}, {54, -0.06}, {60, 0}},                                    // q1
      Track{{0, 0}, {36, 0}, {48, 0.05}, {60, 0}},                                                 // q2
      Track{{0, 0}, {36, 0}, {42, 0.05}, {54, -0.05}, {60, 0}},                                    // q3
      Track{{0, 0}},                                                                               // q4
      Track{{0, 0}},                                                                               // q5
      Track{{0, 0}},                                                                               // q6
      Track{{0, 0}, {12, kTurn}, {36, kTurn}, {60, 2 * kTurn}},                                    // q7
      Track{{0, 0}, {12, 0}, {18, kNearSingular}, {24, 0}, {36, 0}, {48, kMiddleSwing}, {60, 0}},  // q8
      Track{{0, 0}, {24, 0}, {36, kTurn}, {60, 2 * kTurn}},                                        // q9
  };
}

struct TrackPoint {
  double value, rate, acceleration;
};

// Quintic smoothstep between consecutive waypoints: s = 10u³ − 15u⁴ + 6u⁵, u = (t − t0)/T.
TrackPoint evaluate_track(const Track& track, double t) {
  if (t <= track.front().t) return {track.front().value, 0.0, 0.0};
  if (t >= track.back().t) return {track.back().value, 0.0, 0.0};
  std::size_t i = 1;
  while (track[i].t < t) ++i;  // tracks have a handful of waypoints: a linear scan is cheapest
  const Waypoint& a = track[i - 1];
  const Waypoint& b = track[i];
  const double duration = b.t - a.t;
  const double delta = b.value - a.value;
  const double u = (t - a.t) / duration;
  const double s = u * u * u * (10.0 + u * (-15.0 + 6.0 * u));
  const double ds = 30.0 * u * u * (1.0 - u) * (1.0 - u);     // ds/du
  const double dds = 60.0 * u * (1.0 - u) * (1.0 - 2.0 * u);  // d²s/du²
  return {a.value + delta * s, delta * ds / duration, delta * dds / (duration * duration)};
}

MotionState evaluate_tracks(const std::array<Track, 9>& tracks, double t) {
  MotionState state = MotionState::at_rest(9);
  for (int j = 0; j < 9; ++j) {
    const TrackPoint p = evaluate_track(tracks[static_cast<std::size_t>(j)], t);
    state.q[j] = p.value;
    state.qd[j] = p.rate;
    state.qdd[j] = p.acceleration;
  }
  return state;
}

}  // namespace

MotionState paper_motion(double t) {
  MotionState state = MotionState::at_rest(9);
  for (int j = 0; j < 9; ++j) {
    const auto idx = static_cast<std::size_t>(j);
    const double a = kPaperAmplitude[idx];
    const double w = kPaperOmega[idx];
    const double s = std::sin(w * t);
    const double c = std::cos(w * t);
    state.q[j] = a * s;
    state.qd[j] = a * w * c;
    state.qdd[j] = -a * w * w * s;
  }
  return state;
}

MotionState spin_motion(double t) { return evaluate_tracks(spin_tracks(), t); }

Motion paper_scenario() {
  return {"paper scenario", kPaperDuration, std::numeric_limits<double>::infinity(), paper_motion};
}

Motion spin_scenario() {
  // Built once and captured, so sampling does not rebuild the tracks at every instant.
  return {"spin scenario", kSpinDuration, std::numeric_limits<double>::infinity(),
          [tracks = spin_tracks()](double t) { return evaluate_tracks(tracks, t); }};
}

Motion builtin_scenario(std::string_view name) {
  if (name == "paper") return paper_scenario();
  if (name == "spin") return spin_scenario();
  throw params::InputError("--scenario: unknown scenario '" + std::string(name) + "' (expected 'paper' or 'spin')");
}

Motion for_coordinates(Motion motion, int coordinates) {
  if (coordinates == 9) return motion;
  motion.evaluate = [whole = std::move(motion.evaluate), coordinates](double t) { return whole(t).first(coordinates); };
  return motion;
}

}  // namespace flightsim
