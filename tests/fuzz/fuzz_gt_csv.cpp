// libFuzzer target: the ground-truth reader (dynobs::io::parse_gt, the text behind read_gt, gt.csv)
// on the fuzzer's bytes.
#include <cmath>
#include <exception>
#include <set>
#include <utility>

#include "dynobs/io/gt.hpp"
#include "fuzz_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const std::vector<dynobs::io::GtRow> rows = dynobs::io::parse_gt(text, "gt.csv");
    // Promised: an id appears at most once per frame.
    std::set<std::pair<int, int>> seen;
    for (const auto& r : rows) FUZZ_CHECK(seen.insert({r.frame, r.object.id}).second);
    // Promised: a unit orientation and a finite box.
    for (const auto& r : rows) {
      FUZZ_CHECK(std::abs(r.object.q.norm() - 1.0) < 1e-9);
      FUZZ_CHECK(r.object.center.allFinite() && r.object.size.allFinite());
    }
  } catch (const std::exception&) {
  }
  return 0;
}
