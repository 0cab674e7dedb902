// Dispatch of every generated-engine query to the variant compiled for the file's ring count.
#include "runtime/engine/generated_engine.h"

#include <array>

#include <fmt/format.h>

#include "runtime/engine/generated_variants.h"

namespace flightsim::generated_engine {

namespace {

/// The variants by ring count (index n: n rings), built once.
const std::array<Variant, params::kMaxRings + 1>& variants() {
  static const std::array<Variant, params::kMaxRings + 1> table{variant_with_0_rings(), variant_with_1_rings(),
                                                                variant_with_2_rings(), variant_with_3_rings()};
  return table;
}

const Variant& variant_for(const params::Params& p) {
  const std::size_t rings = p.rings.size();
  // Valid parameters have at most kMaxRings rings; say so rather than answer with another model.
  if (rings >= variants().size())
    throw params::InputError(fmt::format("--engine generated: no generated solver for {} rings", rings));
  return variants()[rings];
}

}  // namespace

void require_variant(const params::Params& p) { variant_for(p); }

params::Vec6 leg_lengths(const params::Params& p, const params::Vec6& pose) {
  return variant_for(p).leg_lengths(p, pose);
}

params::Mat6 leg_jacobian(const params::Params& p, const params::Vec6& pose) {
  return variant_for(p).leg_jacobian(p, pose);
}

params::Vec6 leg_rates(const params::Params& p, const params::Vec6& pose, const params::Vec6& pose_rate) {
  return variant_for(p).leg_rates(p, pose, pose_rate);
}

params::Vec6 leg_accelerations(const params::Params& p, const params::Vec6& pose, const params::Vec6& pose_rate,
                               const params::Vec6& pose_acc) {
  return variant_for(p).leg_accelerations(p, pose, pose_rate, pose_acc);
}

params::Efforts inverse_dynamics(const params::Params& p, const params::VecQ& q, const params::VecQ& qd,
                                 const params::VecQ& qdd) {
  return variant_for(p).inverse_dynamics(p, q, qd, qdd);
}

params::VecQ forward_dynamics(const params::Params& p, const params::VecQ& q, const params::VecQ& qd,
                              const params::Vec6& F, const params::VecM& M) {
  return variant_for(p).forward_dynamics(p, q, qd, F, M);
}

ref::LegModel leg_model(const params::Params& p) { return variant_for(p).leg_model(p); }

double gimbal_determinant(const params::Params& p, const params::VecQ& q) {
  return variant_for(p).gimbal_determinant(p, q);
}

}  // namespace flightsim::generated_engine
