#include "dynobs/io/atomic_file.hpp"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <stdexcept>

namespace dynobs::io {

namespace {

// A temporary name in the same directory as `path`, unique per process and call.
std::string temp_name(const std::string& path) {
  static std::atomic<unsigned long> counter{0};
  std::ostringstream s;
  s << path << ".tmp." << ::getpid() << "." << counter++;
  return s.str();
}

}  // namespace

AtomicOfstream::AtomicOfstream(std::string path) : path_(std::move(path)), temp_(temp_name(path_)) {
  out_.open(temp_, std::ios::binary | std::ios::trunc);
  if (!out_)
    throw std::runtime_error(path_ + ": cannot create file (" + std::strerror(errno) + ")");
}

AtomicOfstream::~AtomicOfstream() {
  if (committed_) return;
  out_.close();
  std::error_code ec;
  std::filesystem::remove(temp_, ec);
}

void AtomicOfstream::commit() {
  if (committed_) throw std::logic_error(path_ + ": AtomicOfstream committed twice");
  out_.flush();
  const bool ok = static_cast<bool>(out_);
  out_.close();
  if (!ok || out_.fail()) throw std::runtime_error(path_ + ": write failed");
  std::error_code ec;
  std::filesystem::rename(temp_, path_, ec);
  if (ec) throw std::runtime_error(path_ + ": cannot rename temporary file (" + ec.message() + ")");
  committed_ = true;
}

void write_file_atomic(const std::string& path, const std::string& bytes) {
  AtomicOfstream out(path);
  out.stream().write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.commit();
}

}  // namespace dynobs::io
