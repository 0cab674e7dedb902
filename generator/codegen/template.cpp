// flightsim::codegen - the template renderer.
#include "generator/codegen/template.h"

#include <set>

#include <fmt/format.h>

#include "generator/codegen/error.h"

namespace flightsim::codegen {
namespace {

/// Start of the line containing `pos`, and whether only spaces precede `pos` on it.
bool only_spaces_before(std::string_view text, std::size_t pos, std::size_t& line_start) {
  const std::size_t newline = pos == 0 ? std::string_view::npos : text.rfind('\n', pos - 1);
  line_start = newline == std::string_view::npos ? 0 : newline + 1;
  return text.substr(line_start, pos - line_start).find_first_not_of(' ') == std::string_view::npos;
}

/// `value` with `indent` spaces after every newline that starts a non-empty line (copied in chunks).
std::string indent_continuation_lines(const std::string& value, std::size_t indent) {
  std::string out;
  out.reserve(value.size() + value.size() / 16 * indent);
  const std::string pad(indent, ' ');
  std::size_t start = 0;
  for (std::size_t newline = value.find('\n'); newline != std::string::npos; newline = value.find('\n', start)) {
    out.append(value, start, newline + 1 - start);
    start = newline + 1;
    if (start < value.size() && value[start] != '\n') out += pad;
  }
  out.append(value, start, std::string::npos);
  return out;
}

}  // namespace

std::string render(std::string_view name, std::string_view text, const TemplateValues& values) {
  std::string out;
  std::set<std::string> used;
  std::size_t pos = 0;
  while (true) {
    const std::size_t open = text.find("{{", pos);
    if (open == std::string_view::npos) {
      out.append(text.substr(pos));
      break;
    }
    const std::size_t close = text.find("}}", open);
    if (close == std::string_view::npos) throw Error(fmt::format("template {}: unterminated '{{{{' tag", name));
    const std::string_view tag = text.substr(open + 2, close - open - 2);
    std::size_t line_start = 0;
    const bool starts_line = only_spaces_before(text, open, line_start);
    if (!tag.empty() && tag.front() == '!') {
      // A comment alone on its line disappears with the line.
      const bool line_ends = close + 2 >= text.size() || text[close + 2] == '\n';
      out.append(text.substr(pos, (starts_line && line_ends ? line_start : open) - pos));
      pos = close + 2 + (starts_line && line_ends && close + 2 < text.size() ? 1 : 0);
      continue;
    }
    const std::string key(tag);
    const auto found = values.find(key);
    if (found == values.end()) throw Error(fmt::format("template {}: no value for key '{}'", name, key));
    used.insert(key);
    out.append(text.substr(pos, open - pos));
    out += starts_line ? indent_continuation_lines(found->second, open - line_start) : found->second;
    pos = close + 2;
  }
  for (const auto& [key, value] : values) {
    if (!used.contains(key)) throw Error(fmt::format("template {}: key '{}' is supplied but never used", name, key));
  }
  return out;
}

}  // namespace flightsim::codegen
