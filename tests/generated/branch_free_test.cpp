// Contract test (INTERFACE.md "Generated solver"): a token scan of every generated header, the copy
// the build compiles and the committed one, finds no branch, loop, exception, allocation or dynamic
// container, and no include beyond <cmath> and <Eigen/Core>.
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

namespace {

namespace fs = std::filesystem;

// Keywords and library names that mean a branch, a loop, an exception or an allocation.
const std::set<std::string> kForbiddenWords = {"if",     "for",    "while",   "do",     "switch", "case",
                                               "goto",   "throw",  "try",     "catch",  "new",    "delete",
                                               "malloc", "calloc", "realloc", "alloca", "vector"};
const std::set<std::string> kAllowedIncludes = {"<cmath>", "<Eigen/Core>"};

struct Finding {
  int line = 0;
  std::string what;
  std::string text;
};

/// `source` with comments and string/char literals blanked out (newlines kept, so lines still count).
std::string code_only(const std::string& source) {
  std::string out = source;
  enum class State { Code, LineComment, BlockComment, String, Char } state = State::Code;
  for (std::size_t i = 0; i < out.size(); ++i) {
    const char c = source[i];
    const char next = i + 1 < source.size() ? source[i + 1] : '\0';
    const auto blank = [&out, i] {
      if (out[i] != '\n') out[i] = ' ';
    };
    switch (state) {
      case State::Code:
        if (c == '/' && next == '/') {
          state = State::LineComment;
        } else if (c == '/' && next == '*') {
          state = State::BlockComment;
        } else if (c == '"') {
          state = State::String;
        } else if (c == '\'') {
          state = State::Char;
        }
        if (state != State::Code) blank();
        break;
      case State::LineComment:
        if (c == '\n') state = State::Code;
        blank();
        break;
      case State::BlockComment:
        if (c == '*' && next == '/') {
          blank();
          out[++i] = ' ';
          state = State::Code;
        } else {
          blank();
        }
        break;
      case State::String:
      case State::Char:
        if (c == '\\') {
          blank();
          ++i;
          if (i < out.size()) out[i] = out[i] == '\n' ? '\n' : ' ';
        } else {
          if ((state == State::String && c == '"') || (state == State::Char && c == '\'')) state = State::Code;
          blank();
        }
        break;
    }
  }
  return out;
}

/// Forbidden words (whole identifiers only), '?' and disallowed includes, with line numbers.
std::vector<Finding> scan(const std::string& source) {
  std::vector<Finding> findings;
  std::istringstream code(code_only(source)), original(source);
  std::string line, original_line;
  for (int number = 1; std::getline(code, line) && std::getline(original, original_line); ++number) {
    if (const std::size_t hash = line.find_first_not_of(' '); hash != std::string::npos && line[hash] == '#') {
      std::istringstream directive(original_line.substr(hash + 1));
      std::string name, target;
      directive >> name >> target;
      if (name == "include" && !kAllowedIncludes.contains(target))
        findings.push_back({number, "#include " + target, original_line});
      continue;
    }
    for (std::size_t i = 0; i < line.size();) {
      const auto c = static_cast<unsigned char>(line[i]);
      if (std::isalpha(c) || c == '_') {
        std::size_t end = i;
        while (end < line.size() && (std::isalnum(static_cast<unsigned char>(line[end])) || line[end] == '_')) ++end;
        const std::string word = line.substr(i, end - i);
        if (kForbiddenWords.contains(word)) findings.push_back({number, word, original_line});
        i = end;
      } else if (std::isdigit(c)) {
        while (i < line.size() && (std::isalnum(static_cast<unsigned char>(line[i])) || line[i] == '.')) ++i;
      } else {
        if (c == '?') findings.push_back({number, "?", original_line});
        ++i;
      }
    }
  }
  return findings;
}

std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<fs::path> headers_in(const fs::path& root) {
  std::vector<fs::path> headers;
  for (const auto& entry : fs::recursive_directory_iterator(root))
    if (entry.is_regular_file() && entry.path().extension() == ".hpp") headers.push_back(entry.path());
  std::sort(headers.begin(), headers.end());
  return headers;
}

/// Reports every finding of one header (file, line, what, the line itself) and expects none.
void check_clean(const fs::path& header, const std::vector<Finding>& findings) {
  std::string report;
  for (const Finding& f : findings) report += "\n  line " + std::to_string(f.line) + ": " + f.what + "   | " + f.text;
  INFO(header.string() << ": " << findings.size() << " forbidden tokens" << report);
  CHECK(findings.empty());
}

}  // namespace

TEST_CASE("The scanner finds forbidden tokens in code and ignores comments, literals and longer names", "[generated]") {
  const std::string sample =
      "#include <vector>\n"
      "// if while for new: only a comment\n"
      "const T life = format_if + new_value;  /* throw */\n"
      "const T t1 = x > 0 ? x : -x;\n"
      "if (t1) { std::vector<T> v; }\n"
      "const char* s = \"goto switch\";\n"
      "T* p = new T;\n"
      "const T t2 = T(1e-5);\n";
  const std::vector<Finding> findings = scan(sample);
  std::vector<std::string> found;
  for (const Finding& f : findings) found.push_back(std::to_string(f.line) + ":" + f.what);
  CHECK(found == std::vector<std::string>{"1:#include <vector>", "4:?", "5:if", "5:vector", "7:new"});
}

TEST_CASE("No generated header contains a branch, loop, throw, allocation or foreign include", "[generated]") {
  for (const fs::path& root : {fs::path(FLIGHTSIM_GENERATED_DIR), fs::path(FLIGHTSIM_COMMITTED_GENERATED_DIR)}) {
    const std::vector<fs::path> headers = headers_in(root);
    std::set<std::string> names;
    for (const fs::path& h : headers) names.insert(fs::relative(h, root).generic_string());
    INFO("headers under " << root.string());
    CHECK(names.contains("flightsim/default_solver.hpp"));
    CHECK(names.contains("flightsim/solver.hpp"));
    CHECK(names.contains("flightsim/linear_solve.hpp"));
    for (const fs::path& header : headers) check_clean(header, scan(read(header)));
  }
}
