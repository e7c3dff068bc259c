// The JSON of summary.json, provenance.json and `sphconv bench`:
// nlohmann::ordered_json (members stay in the order they are set) and one
// way to write it.  Numbers: nlohmann writes a double as the shortest
// decimal that reads back to the same double (Grisu2, at most 17
// significant digits), so every value round-trips (tests/lib/json_test.cpp);
// NaN and ±inf, which JSON lacks, are written as null.  Strings are written
// as UTF-8; an invalid byte (a file name, say) becomes U+FFFD instead of
// failing the write.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace sphconv {

using Json = nlohmann::ordered_json;

// indent < 0: one line without spaces; else members one per line, indented.
inline std::string json_text(const Json& j, int indent = 2) {
  return j.dump(indent, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

}  // namespace sphconv
