// SAX walk that tracks the key path and stops at the first parse error (see json_locator.h).
#include "params/json_locator.h"

#include <vector>

#include <nlohmann/json.hpp>

namespace flightsim::params {
namespace {

using Json = nlohmann::json;

class PathTracker final : public nlohmann::json_sax<Json> {
 public:
  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t) override { return value(); }
  bool number_unsigned(number_unsigned_t) override { return value(); }
  bool number_float(number_float_t, const string_t&) override { return value(); }
  bool string(string_t&) override { return value(); }
  bool binary(binary_t&) override { return value(); }
  bool start_object(std::size_t) override {
    value();
    frames_.push_back({false, -1, {}});
    return true;
  }
  bool key(string_t& name) override {
    frames_.back().key = name;
    return true;
  }
  bool end_object() override { return close(); }
  bool start_array(std::size_t) override {
    value();
    frames_.push_back({true, -1, {}});
    return true;
  }
  bool end_array() override { return close(); }
  bool parse_error(std::size_t, const std::string&, const Json::exception&) override {
    failed_ = true;
    return false;
  }

  // Path of the value that was about to be read: an array's next element is index + 1.
  std::string pending_path() const {
    std::string path;
    for (const Frame& frame : frames_) {
      if (frame.is_array) {
        // Appended piecewise: GCC 12 reports a false -Wrestrict for "[" + std::to_string(...).
        path += '[';
        path += std::to_string(&frame == &frames_.back() ? frame.index + 1 : frame.index);
        path += ']';
      } else {
        if (!path.empty()) path += '.';
        path += frame.key;
      }
    }
    return path.empty() ? "top level" : path;
  }
  bool failed() const { return failed_; }

 private:
  struct Frame {
    bool is_array;
    long index;
    std::string key;
  };
  bool value() {
    if (!frames_.empty() && frames_.back().is_array) ++frames_.back().index;
    return true;
  }
  bool close() {
    frames_.pop_back();
    return true;
  }
  std::vector<Frame> frames_;
  bool failed_ = false;
};

}  // namespace

std::string failing_value_path(std::string_view json_text) {
  PathTracker tracker;
  Json::sax_parse(json_text.begin(), json_text.end(), &tracker);
  return tracker.failed() ? tracker.pending_path() : std::string();
}

}  // namespace flightsim::params
