// A minimal JSON writer for run summaries and provenance records.  Written by
// hand because no JSON library is among the project's dependencies and the
// output needs only objects, arrays, strings and numbers.
#pragma once

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

namespace sphconv {

inline std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

// Round-trip precision; non-finite numbers (not JSON) become null.
inline std::string json_number(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// An object written member by member, in order.
class JsonObject {
 public:
  JsonObject& add(const std::string& key, const std::string& raw_json) {
    members_.push_back(json_string(key) + ": " + raw_json);
    return *this;
  }
  JsonObject& str(const std::string& key, const std::string& v) { return add(key, json_string(v)); }
  JsonObject& num(const std::string& key, double v) { return add(key, json_number(v)); }
  JsonObject& integer(const std::string& key, long long v) { return add(key, std::to_string(v)); }
  JsonObject& boolean(const std::string& key, bool v) { return add(key, v ? "true" : "false"); }
  JsonObject& nums(const std::string& key, const std::vector<double>& v) {
    std::string a = "[";
    for (std::size_t i = 0; i < v.size(); ++i) a += (i ? ", " : "") + json_number(v[i]);
    return add(key, a + "]");
  }
  std::string dump(int indent = 0) const {
    const std::string pad(indent + 2, ' ');
    std::string s = "{\n";
    for (std::size_t i = 0; i < members_.size(); ++i)
      s += pad + members_[i] + (i + 1 < members_.size() ? ",\n" : "\n");
    return s + std::string(indent, ' ') + "}";
  }

 private:
  std::vector<std::string> members_;
};

}  // namespace sphconv
