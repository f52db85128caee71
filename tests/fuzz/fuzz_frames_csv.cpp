// libFuzzer target: the frame index reader (dynobs::io::read_frame_index, frames.csv) on a file of
// the fuzzer's bytes.
#include <exception>

#include "dynobs/io/recording.hpp"
#include "fuzz_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path =
      dynobs::fuzz::write_input(dynobs::fuzz::work_dir() / "frames.csv", data, size);
  try {
    const std::vector<dynobs::io::FrameInfo> frames = dynobs::io::read_frame_index(path);
    // Promised: frame numbers 0..999999, strictly increasing; counts >= 0 or -1 (unknown).
    for (std::size_t i = 0; i < frames.size(); ++i) {
      FUZZ_CHECK(frames[i].frame >= 0 && frames[i].frame <= 999999);
      FUZZ_CHECK(i == 0 || frames[i - 1].frame < frames[i].frame);
      FUZZ_CHECK(frames[i].points >= -1);
    }
  } catch (const std::exception&) {
  }
  return 0;
}
