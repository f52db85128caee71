// Reading a whole file (writing one atomically is dynobs/io/atomic_file.hpp's job).
#pragma once

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace dynobs::util {

/// The bytes of the file at `path`; throws std::runtime_error("PATH: cannot open file (why)").
inline std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open file (" + std::strerror(errno) + ")");
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) throw std::runtime_error(path + ": read error");
  return s.str();
}

}  // namespace dynobs::util
