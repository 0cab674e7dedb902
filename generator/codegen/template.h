// flightsim::codegen - logic-less text templates: `{{key}}` substitution and `{{! comment }}`.
//
// Strict on both sides: rendering fails if the template names a key that was not supplied, or if a
// supplied key is never used (a typo in either place cannot pass silently). When a placeholder is
// the first thing on its line, every line of a multi-line value gets the same indentation, so the
// output is tidy without a formatter whose version would change the bytes. Loops and conditionals
// stay in C++ (emit.cpp), where they can be unit tested.
#pragma once

#include <map>
#include <string>
#include <string_view>

namespace flightsim::codegen {

/// Key -> value. Ordered, so error messages and iteration are deterministic.
using TemplateValues = std::map<std::string, std::string>;

/// `template_text` with every `{{key}}` replaced and every `{{! ... }}` comment (plus its line, if
/// the comment is alone on it) removed. Throws Error naming `template_name` and the key on a missing
/// key, an unused key or an unterminated tag.
std::string render(std::string_view template_name, std::string_view template_text, const TemplateValues& values);

}  // namespace flightsim::codegen
