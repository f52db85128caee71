// The one temporary-directory scheme of the tests: a fresh directory per test (and tag), named
// after the test so that ctest's parallel test processes never share one, removed afterwards.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace dynobs::test {

/// Creates /tmp/dynobs_test_<suite>_<test>[_<tag>]_<pid>/ (empty) and removes it on destruction.
class TempDir {
 public:
  /// A directory for the running test; `tag` tells several of one test apart.
  explicit TempDir(const std::string& tag = "") {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    const std::string test =
        info ? std::string(info->test_suite_name()) + "_" + info->name() : "no_test";
    path_ =
        std::filesystem::temp_directory_path() /
        ("dynobs_test_" + test + (tag.empty() ? "" : "_" + tag) + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  /// DIR/name (not created).
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  /// The directory.
  std::string str() const { return path_.string(); }
  /// The directory as a path.
  const std::filesystem::path& path() const { return path_; }
  /// Names of all entries in the directory, sorted.
  std::vector<std::string> entries() const {
    std::vector<std::string> out;
    for (const auto& e : std::filesystem::directory_iterator(path_))
      out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
  }

 private:
  std::filesystem::path path_;
};

/// Writes `text` to `path` (test fixtures only).
inline void write_text(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

/// The bytes of the file at `path`, or "" if it cannot be read (test fixtures only).
inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

/// The message of the exception `fn` throws, or "" if it does not throw.
template <typename Fn>
std::string error_of(Fn&& fn) {
  try {
    fn();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

}  // namespace dynobs::test
