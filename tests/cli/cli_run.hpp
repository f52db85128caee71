// Running the dynobs executable from a test, as a user does (for the suites besides test_cli.cpp).
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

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

}  // namespace dynobs::test
