// Dispatch of the generated engine to the variant compiled for the file's ring count.
#include "runtime/engine/generated_engine.h"

#include <array>

#include <fmt/format.h>

#include "runtime/engine/generated_variants.h"

namespace flightsim::generated_engine {

BoundFunctions bind(const params::Params& p) {
  // The variants by ring count (index n: n rings), built once.
  static const std::array<Variant, params::kMaxRings + 1> variants{variant_with_0_rings(), variant_with_1_rings(),
                                                                   variant_with_2_rings(), variant_with_3_rings()};
  const std::size_t rings = p.rings.size();
  // Valid parameters have at most kMaxRings rings; say so rather than answer with another model.
  if (rings >= variants.size())
    throw params::InputError(fmt::format("--engine generated: no generated solver for {} rings", rings));
  return variants[rings].bind(p);
}

}  // namespace flightsim::generated_engine
