// Running the dynobs executable from a test, as a user does (for the suites besides test_cli.cpp).
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

#include "temp_dir.hpp"

namespace dynobs::test {

/// What a command did: its exit code (-1 if it did not exit, e.g. killed) and its output.
struct CliResult {
  int code = -1;
  std::string out;  ///< stdout and stderr
};

/// Runs `prefix` + BINARY + " " + args, capturing stdout and stderr.
inline CliResult dynobs_cli(const std::string& args, const std::string& prefix = "",
                            const std::string& binary = DYNOBS_BIN) {
  const std::string cmd = prefix + binary + " " + args + " 2>&1";
  CliResult r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  std::size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

/// DIR/group/name, where DIR is one temporary directory per test process (removed at its end) and
/// DIR/group is created: each suite writes into a group of its own.
inline std::filesystem::path scratch(const std::string& group, const std::string& name) {
  static const TempDir dir;
  const std::filesystem::path g = dir.path() / group;
  std::filesystem::create_directories(g);
  return g / name;
}

/// Records `seconds` of `scenario` into `dir` with `dynobs sim` (once: an existing `dir` is kept)
/// and returns `dir`; a failing command fails the calling test.
inline std::filesystem::path recorded(const std::filesystem::path& dir, const std::string& scenario,
                                      const std::string& seconds,
                                      const std::string& binary = DYNOBS_BIN) {
  if (!std::filesystem::exists(dir)) {
    const CliResult r =
        dynobs_cli("sim " + scenario + " --duration " + seconds + " --quiet --out " + dir.string(),
                   "", binary);
    EXPECT_EQ(r.code, 0) << r.out;
  }
  return dir;
}

}  // namespace dynobs::test
