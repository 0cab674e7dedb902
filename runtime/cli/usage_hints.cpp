#include "runtime/cli/usage_hints.h"

#include <algorithm>
#include <string_view>

#include <fmt/format.h>

namespace flightsim::cli {
namespace {

/// Levenshtein distance: insertions, deletions and substitutions, one row of the table at a time.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string join(const std::vector<std::string>& words, std::string_view separator) {
  std::string out;
  for (const std::string& w : words) out += (out.empty() ? "" : std::string(separator)) + w;
  return out;
}

/// A piece of a vector: digits, signs, points, exponents and commas only ("0,", ",0.5", "-1e-3").
bool looks_like_vector_piece(std::string_view token) {
  if (token.empty() || token.starts_with("--")) return false;
  const bool allowed = std::all_of(token.begin(), token.end(), [](char c) {
    return (c >= '0' && c <= '9') || c == '.' || c == ',' || c == '-' || c == '+' || c == 'e' || c == 'E';
  });
  return allowed && std::any_of(token.begin(), token.end(), [](char c) { return c >= '0' && c <= '9'; });
}

}  // namespace

std::optional<std::string> unknown_command_message(std::span<const char* const> args,
                                                   const std::vector<std::string>& commands) {
  if (args.size() < 2) return std::nullopt;
  const std::string_view word = args[1];
  if (word.empty() || word.front() == '-' || std::find(commands.begin(), commands.end(), word) != commands.end())
    return std::nullopt;
  const auto nearest = std::min_element(commands.begin(), commands.end(), [word](const auto& a, const auto& b) {
    return edit_distance(word, a) < edit_distance(word, b);
  });
  // Close means at most two edits, and fewer than the word's length (so "x" does not suggest "ik").
  if (nearest != commands.end()) {
    const std::size_t distance = edit_distance(word, *nearest);
    if (distance <= 2 && distance < word.size()) {
      return fmt::format("unknown command '{}'; did you mean '{}'?", word, *nearest);
    }
  }
  return fmt::format("unknown command '{}' (the commands are {})", word, join(commands, ", "));
}

std::optional<std::string> split_vector_message(std::span<const char* const> args) {
  for (std::size_t i = 1; i + 2 < args.size(); ++i) {
    const std::string_view option = args[i];
    if (!option.starts_with("--") || option.find('=') != std::string_view::npos) continue;
    std::vector<std::string> pieces;
    for (std::size_t k = i + 1; k < args.size() && looks_like_vector_piece(args[k]); ++k) pieces.emplace_back(args[k]);
    if (pieces.size() < 2) continue;
    // Rejoin as the user meant it: a comma between two pieces unless one of them already has it.
    std::string joined = pieces.front();
    for (std::size_t k = 1; k < pieces.size(); ++k) {
      if (joined.back() != ',' && pieces[k].front() != ',') joined += ',';
      joined += pieces[k];
    }
    return fmt::format(
        "{}: the vector was split at its spaces into {} arguments ({}); write it as one argument, without "
        "spaces: {} {} (or in quotes: {} \"{}\")",
        option, pieces.size(), join(pieces, " "), option, joined, option, join(pieces, " "));
  }
  return std::nullopt;
}

}  // namespace flightsim::cli
