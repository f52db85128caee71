// libFuzzer target: the perception parameter file reader (dynobs::io::read_params_file and
// apply_params_file, --params P.yaml) on a file of the fuzzer's bytes.
#include <exception>

#include "dynobs/io/params_file.hpp"
#include "fuzz_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path =
      dynobs::fuzz::write_input(dynobs::fuzz::work_dir() / "params.yaml", data, size);
  try {
    dynobs::io::read_params_file(path);
  } catch (const std::exception&) {
  }
  try {
    dynobs::PipelineConfig config;
    dynobs::io::apply_params_file(config, path);
  } catch (const std::exception&) {
  }
  return 0;
}
