#include "dynobs/eval/json.hpp"

#include <cmath>

#include "dynobs/io/csv.hpp"
#include "dynobs/util/atomic_file.hpp"
#include "dynobs/util/text.hpp"

namespace dynobs::eval {

Json rounded(double v, int digits) {
  if (!std::isfinite(v)) return Json();
  // The double nearest to the printed decimals: the shortest text of it is those decimals.
  return *text::to_double(io::format_fixed(v, digits));
}

std::string json_text(const Json& j) {
  return j.dump(2) + "\n";
}

void write_json(const std::string& path, const Json& j) {
  util::write_file_atomic(path, json_text(j));
}

}  // namespace dynobs::eval
