// libFuzzer target: the scenario file reader (dynobs::io::load_scenario) on a file of the
// fuzzer's bytes. The file lies in WORK/scenarios/ beside a link WORK/scenes to the repository's
// scenes, so that the shipped scenarios (the seed corpus) find their `scene: ../scenes/...`.
#include <exception>
#include <filesystem>

#include "dynobs/io/scenario.hpp"
#include "fuzz_file.hpp"

namespace {

std::filesystem::path scenario_path() {
  static const std::filesystem::path file = [] {
    const std::filesystem::path root = dynobs::fuzz::work_dir();
    std::filesystem::create_directories(root / "scenarios");
    std::filesystem::create_directory_symlink(DYNOBS_SOURCE_DIR "/scenes", root / "scenes");
    return root / "scenarios" / "fuzz.yaml";
  }();
  return file;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = dynobs::fuzz::write_input(scenario_path(), data, size);
  try {
    dynobs::io::load_scenario(path);
  } catch (const std::exception&) {
  }
  return 0;
}
