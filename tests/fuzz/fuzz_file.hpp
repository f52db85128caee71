// What the libFuzzer targets share: the fuzzer's bytes as a file that the readers open by path,
// and the rule for a finding. A reader may refuse any input with an exception (that is its job);
// a crash, a hang, a sanitizer report, or a result that breaks the reader's documented promises
// (FUZZ_CHECK) is a finding.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace dynobs::fuzz {

/// A private directory for this fuzzing process (/tmp/dynobs_fuzz_<pid>), removed at exit.
inline const std::filesystem::path& work_dir() {
  static const std::filesystem::path dir = [] {
    std::filesystem::path d =
        std::filesystem::temp_directory_path() / ("dynobs_fuzz_" + std::to_string(::getpid()));
    std::filesystem::remove_all(d);
    std::filesystem::create_directories(d);
    static const std::filesystem::path to_remove = d;
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(to_remove, ec);
    });
    return d;
  }();
  return dir;
}

/// Writes the fuzzer's bytes to `path` (replacing it) and returns `path`.
inline std::string write_input(const std::filesystem::path& path, const std::uint8_t* data,
                               std::size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) {
    std::fprintf(stderr, "fuzz: cannot write %s\n", path.string().c_str());
    std::abort();
  }
  return path.string();
}

}  // namespace dynobs::fuzz

/// A promise of the reader that an accepted input must keep; a broken one aborts (a finding).
#define FUZZ_CHECK(cond)                                                                 \
  do {                                                                                   \
    if (!(cond)) {                                                                       \
      std::fprintf(stderr, "%s:%d: FUZZ_CHECK failed: %s\n", __FILE__, __LINE__, #cond); \
      std::abort();                                                                      \
    }                                                                                    \
  } while (0)
