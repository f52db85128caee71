// libFuzzer target: the PCD reader (dynobs::io::read_pcd, the strict header check, then PCL's
// PCDReader) on a file of the fuzzer's bytes.
#include <cmath>
#include <exception>

#include "dynobs/io/pcd.hpp"
#include "fuzz_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path =
      dynobs::fuzz::write_input(dynobs::fuzz::work_dir() / "frame.pcd", data, size);
  try {
    const dynobs::Scan scan = dynobs::io::read_pcd(path);
    const std::size_t n = scan.points.size();
    FUZZ_CHECK(scan.time.size() == n && scan.line.size() == n);
    FUZZ_CHECK(scan.label.empty() || scan.label.size() == n);
    for (const auto& p : scan.points)
      FUZZ_CHECK(std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z()));
  } catch (const std::exception&) {
    // A refused file: the reader's job.
  }
  return 0;
}
