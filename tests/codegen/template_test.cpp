// codegen::render: {{key}} substitution, {{! comments }}, indentation of multi-line values, the strict
// errors, and that each real template in templates/ uses exactly the keys its header comment lists.
#include "generator/codegen/template.h"

#include <fstream>
#include <sstream>
#include <string>

#include <catch2/catch.hpp>

#include "generator/codegen/emit.h"
#include "generator/codegen/error.h"

namespace {

namespace codegen = flightsim::codegen;
using codegen::TemplateValues;

/// Renders `text` and reports template, values, result and expectation together.
void check_render(const std::string& text, const TemplateValues& values, const std::string& expected) {
  std::string shown_values;
  for (const auto& [key, value] : values) shown_values += "\n  " + key + " = [" + value + "]";
  const std::string actual = codegen::render("test.tmpl", text, values);
  INFO("template [" << text << "]\nvalues:" << shown_values << "\nresult   [" << actual << "]\nexpected [" << expected
                    << "]");
  CHECK(actual == expected);
}

std::string read_template(const std::string& name) {
  std::ifstream in(std::string(FLIGHTSIM_TEMPLATE_DIR) + "/" + name, std::ios::binary);
  REQUIRE(in);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The keys listed after "keys:" in a template's leading comment, each given the value "<key>".
TemplateValues documented_keys(const std::string& text) {
  const std::size_t start = text.find("keys:");
  REQUIRE(start != std::string::npos);
  const std::size_t end = text.find("}}", start);
  std::istringstream list(text.substr(start + 5, end - start - 5));
  TemplateValues values;
  std::string key;
  while (std::getline(list, key, ',')) {
    const std::size_t first = key.find_first_not_of(" \n");
    const std::size_t last = key.find_last_not_of(" \n");
    if (first == std::string::npos) continue;
    const std::string trimmed = key.substr(first, last - first + 1);
    if (trimmed == "none") continue;  // a template without placeholders says so
    values.emplace(trimmed, "<" + trimmed + ">");
  }
  return values;
}

}  // namespace

TEST_CASE("Keys are replaced by their values, as often as they occur", "[template]") {
  check_render("Hello {{name}}!", {{"name", "world"}}, "Hello world!");
  check_render("{{a}}{{b}}{{a}}", {{"a", "x"}, {"b", "y"}}, "xyx");
  check_render("no tags at all\n", {}, "no tags at all\n");
  check_render("{{empty}}|", {{"empty", ""}}, "|");
  check_render("value with braces {{v}}", {{"v", "{ } {{ not a tag }}"}}, "value with braces { } {{ not a tag }}");
}

TEST_CASE("Comments are stripped, with their line when they stand alone on it", "[template]") {
  check_render("a{{! inline }}b", {}, "ab");
  check_render("{{! alone }}\nnext line\n", {}, "next line\n");
  check_render("first\n{{! spans\n    two lines }}\nlast", {}, "first\nlast");
  check_render("  {{! indented, alone }}\nbody {{x}}\n", {{"x", "1"}}, "body 1\n");
  check_render("keep {{! trailing comment }}\n", {}, "keep \n");
}

TEST_CASE("A placeholder alone on its line indents every line of a multi-line value", "[template]") {
  check_render("{\n  {{body}}\n}\n", {{"body", "a;\nb;\n\nc;"}}, "{\n  a;\n  b;\n\n  c;\n}\n");
  check_render("    {{v}}", {{"v", "1\n2"}}, "    1\n    2");
  // Not at the start of a line: continuation lines are left as they are.
  check_render("x = {{v}};", {{"v", "1 +\n2"}}, "x = 1 +\n2;");
  check_render("  {{v}}\n", {{"v", "ends with newline\n"}}, "  ends with newline\n\n");
}

TEST_CASE("A missing key, an unused key or an unterminated tag is an error naming template and key", "[template]") {
  CHECK_THROWS_AS(codegen::render("f.tmpl", "{{present}} {{absent}}", {{"present", "1"}}), codegen::Error);
  CHECK_THROWS_WITH(codegen::render("f.tmpl", "{{present}} {{absent}}", {{"present", "1"}}),
                    Catch::Contains("f.tmpl") && Catch::Contains("'absent'"));
  CHECK_THROWS_AS(codegen::render("g.tmpl", "{{a}}", {{"a", "1"}, {"typo", "2"}}), codegen::Error);
  CHECK_THROWS_WITH(codegen::render("g.tmpl", "{{a}}", {{"a", "1"}, {"typo", "2"}}),
                    Catch::Contains("g.tmpl") && Catch::Contains("'typo'"));
  CHECK_THROWS_AS(codegen::render("h.tmpl", "text {{open", {{"open", "1"}}), codegen::Error);
  CHECK_THROWS_WITH(codegen::render("h.tmpl", "text {{open", {{"open", "1"}}),
                    Catch::Contains("h.tmpl") && Catch::Contains("unterminated"));
  CHECK_THROWS_AS(codegen::render("i.tmpl", "{{! never closed", {}), codegen::Error);
  CHECK_THROWS_AS(codegen::render("j.tmpl", "{{ spaced }}", {{"spaced", "1"}}), codegen::Error);  // keys are exact
}

TEST_CASE("Each template in templates/ renders with exactly the keys its header comment lists", "[template]") {
  for (const char* name : codegen::kTemplateFiles) {
    const std::string text = read_template(name);
    const TemplateValues keys = documented_keys(text);
    INFO(name << " documents " << keys.size() << " keys");
    CHECK((!keys.empty() || text.find("keys: none }}") != std::string::npos));
    std::string rendered;
    CHECK_NOTHROW(rendered = codegen::render(name, text, keys));
    CHECK(rendered.find("{{") == std::string::npos);
    CHECK(rendered.find("keys:") == std::string::npos);  // the header comment is stripped
    for (const auto& [key, value] : keys) {
      INFO("key " << key);
      CHECK(rendered.find(value) != std::string::npos);
    }
  }
}
