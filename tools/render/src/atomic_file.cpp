#include "atomic_file.hpp"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace dynobs::render::detail {

std::string temp_name_for(const std::string& path) {
  static std::atomic<int> counter{0};
  return path + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
}

void check_writable_target(const std::string& who, const std::string& path) {
  namespace fs = std::filesystem;
  if (path.empty()) throw std::runtime_error(who + ": empty output path");
  std::error_code ec;
  const fs::path p(path);
  const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
  if (!fs::is_directory(dir, ec)) {
    throw std::runtime_error(who + ": cannot write " + path + ": directory " + dir.string() +
                             " does not exist");
  }
  if (fs::is_directory(p, ec)) {
    throw std::runtime_error(who + ": cannot write " + path + ": it is a directory");
  }
}

void commit_file(const std::string& who, const std::string& from, const std::string& to) {
  if (std::rename(from.c_str(), to.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(from.c_str());
    throw std::runtime_error(who + ": cannot rename the temporary file to " + to + ": " + why);
  }
}

}  // namespace dynobs::render::detail
