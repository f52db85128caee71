// JSON for every report file, through nlohmann-json: objects keep the order their keys were set
// in, and every real number is rounded to the decimals it is reported with, so the same run always
// writes the same text (nlohmann prints the shortest form: 0.500000 is written 0.5).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace dynobs::eval {

/// A JSON value whose objects keep insertion order.
using Json = nlohmann::ordered_json;

/// `v` rounded to `digits` decimals, or null if it is not finite (NaN: undefined metric).
Json rounded(double v, int digits = 6);

/// The text of a JSON file: 2-space indent, a final newline.
std::string json_text(const Json& j);

/// Writes json_text(j) to `path` atomically.
void write_json(const std::string& path, const Json& j);

}  // namespace dynobs::eval
