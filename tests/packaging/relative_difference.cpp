// relative_difference a1,a2,.. b1,b2,..: prints max_i |a_i - b_i| / max_i |b_i| (for consumer_case.cmake,
// since CMake has no floating-point arithmetic). Exit 2 on malformed input.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

namespace {

bool parse(const char* text, std::vector<double>& values) {
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || !std::isfinite(v)) return false;
    values.push_back(v);
  }
  return !values.empty();
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<double> a, b;
  if (argc != 3 || !parse(argv[1], a) || !parse(argv[2], b) || a.size() != b.size()) {
    std::fprintf(stderr, "usage: relative_difference a1,a2,.. b1,b2,.. (finite numbers, equal counts)\n");
    return 2;
  }
  double worst = 0, scale = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    worst = std::max(worst, std::abs(a[i] - b[i]));
    scale = std::max(scale, std::abs(b[i]));
  }
  std::printf("%.3g\n", scale > 0 ? worst / scale : worst);
  return 0;
}
