// libFuzzer target: the TUM poses reader (dynobs::io::parse_tum, the text behind read_tum) on the
// fuzzer's bytes.
#include <cmath>
#include <exception>

#include "dynobs/io/tum.hpp"
#include "fuzz_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const std::vector<dynobs::Pose> poses = dynobs::io::parse_tum(text, "poses.txt");
    for (std::size_t i = 0; i < poses.size(); ++i) {
      const dynobs::Pose& p = poses[i];
      FUZZ_CHECK(std::isfinite(p.t) && p.p.allFinite());
      // Promised: quaternions are normalised; timestamps do not decrease.
      FUZZ_CHECK(std::abs(p.q.norm() - 1.0) < 1e-9);
      FUZZ_CHECK(i == 0 || poses[i - 1].t <= p.t);
    }
  } catch (const std::exception&) {
  }
  return 0;
}
