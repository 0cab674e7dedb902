// Firmware - a deliberately non-firmware-ready source: the self-test of check_cortex_m4f.cmake must
// report each defect planted here (a double literal in float code, a heap allocation), proving that
// the real check would catch them in the generated solver.
#include <cstddef>

/// A float filter whose coefficient is an unsuffixed (double) literal: x is promoted, multiplied in
/// software double arithmetic (__aeabi_dmul) and converted back.
float canary_scaled(float x) { return static_cast<float>(x * 0.1); }

/// A scratch buffer from the heap: operator new[] and delete[] on the target.
float canary_heap_sum(std::size_t n) {
  float* const buffer = new float[n];
  for (std::size_t i = 0; i < n; ++i) buffer[i] = static_cast<float>(i);
  float sum = 0.0f;
  for (std::size_t i = 0; i < n; ++i) sum += buffer[i];
  delete[] buffer;
  return sum;
}
