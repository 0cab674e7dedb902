// Tests - reading back the float32 base64 arrays of the 3-D page (runtime/output/float_pack.h).
#pragma once

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace flightsim::test {

inline std::vector<float> decode_float32_base64(std::string_view text) {
  constexpr std::string_view alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  if (text.size() % 4 != 0) throw std::runtime_error("base64 length not a multiple of 4");
  std::vector<std::uint8_t> bytes;
  for (std::size_t i = 0; i < text.size(); i += 4) {
    std::uint32_t group = 0;
    int padding = 0;
    for (std::size_t j = 0; j < 4; ++j) {
      group <<= 6;
      if (text[i + j] == '=') {
        ++padding;
        continue;
      }
      const std::size_t digit = alphabet.find(text[i + j]);
      if (digit == std::string_view::npos) throw std::runtime_error("not a base64 digit");
      group |= static_cast<std::uint32_t>(digit);
    }
    for (int k = 0; k < 3 - padding; ++k) bytes.push_back(static_cast<std::uint8_t>(group >> (16 - 8 * k)));
  }
  if (bytes.size() % 4 != 0) throw std::runtime_error("not a whole number of float32");
  std::vector<float> values(bytes.size() / 4);
  for (std::size_t v = 0; v < values.size(); ++v) {
    const std::uint32_t bits = std::uint32_t{bytes[4 * v]} | (std::uint32_t{bytes[4 * v + 1]} << 8) |
                               (std::uint32_t{bytes[4 * v + 2]} << 16) | (std::uint32_t{bytes[4 * v + 3]} << 24);
    std::memcpy(&values[v], &bits, sizeof bits);
  }
  return values;
}

}  // namespace flightsim::test
