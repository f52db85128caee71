// libFuzzer target: the tracker-output reader (dynobs::io::parse_tracks, the text behind
// read_tracks, tracks.csv) on the fuzzer's bytes.
#include <exception>
#include <set>
#include <utility>

#include "dynobs/io/tracks_csv.hpp"
#include "fuzz_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const std::vector<dynobs::io::TrackRow> rows = dynobs::io::parse_tracks(text, "tracks.csv");
    // Promised: an id appears at most once per frame.
    std::set<std::pair<int, int>> seen;
    for (const auto& r : rows) FUZZ_CHECK(seen.insert({r.frame, r.track.id}).second);
    // Promised: the box axes are a rotation, the box is finite.
    for (const auto& r : rows) {
      const Eigen::Matrix3d& a = r.track.box.axes;
      FUZZ_CHECK((a.transpose() * a).isApprox(Eigen::Matrix3d::Identity(), 1e-9));
      FUZZ_CHECK(r.track.box.center.allFinite() && r.track.box.size.allFinite());
    }
  } catch (const std::exception&) {
  }
  return 0;
}
