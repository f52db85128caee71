// Whole-file writes that never leave a half-written file: write to a temporary name in the same
// directory, then rename over the target (atomic on POSIX file systems). Every writer of an
// output file (CSV, PCD, JSON, YAML, PNG, MP4) goes through AtomicFile.
#pragma once

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace dynobs::util {

/// A temporary file next to `path` that replaces `path` on commit(); if never committed (e.g.
/// during stack unwinding) the temporary is removed and `path` is left untouched.
class AtomicFile {
 public:
  /// Checks that `path` can be written (its directory exists, it is no directory) and picks a
  /// temporary name `path.tmp.<pid>.<n>` beside it; throws std::runtime_error naming `path`.
  explicit AtomicFile(std::string path) : path_(std::move(path)) {
    namespace fs = std::filesystem;
    static std::atomic<unsigned long> counter{0};
    if (path_.empty()) throw std::runtime_error("cannot write a file with an empty name");
    std::error_code ec;
    const fs::path p(path_);
    const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
    if (!fs::is_directory(dir, ec))
      throw std::runtime_error("cannot write " + path_ + ": directory " + dir.string() +
                               " does not exist");
    if (fs::is_directory(p, ec))
      throw std::runtime_error("cannot write " + path_ + ": it is a directory");
    temp_ = path_ + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
  }
  ~AtomicFile() {
    if (!committed_) discard();
  }
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  /// The temporary file to write (created by the caller).
  const std::string& temp_path() const { return temp_; }
  /// The final path.
  const std::string& path() const { return path_; }
  /// Renames the temporary file onto the target; throws naming `path` (the temporary is removed).
  void commit() {
    if (committed_) throw std::logic_error(path_ + ": AtomicFile committed twice");
    std::error_code ec;
    std::filesystem::rename(temp_, path_, ec);
    if (ec) {
      discard();
      throw std::runtime_error(path_ + ": cannot rename temporary file (" + ec.message() + ")");
    }
    committed_ = true;
  }
  /// Removes the temporary file now (nothing happens to `path`).
  void discard() {
    std::error_code ec;
    std::filesystem::remove(temp_, ec);
  }

 private:
  std::string path_;
  std::string temp_;
  bool committed_ = false;
};

/// A binary stream to an AtomicFile.
class AtomicOfstream {
 public:
  /// Opens a temporary file next to `path`; throws naming `path` on failure.
  explicit AtomicOfstream(std::string path) : file_(std::move(path)) {
    out_.open(file_.temp_path(), std::ios::binary | std::ios::trunc);
    if (!out_)
      throw std::runtime_error(file_.path() + ": cannot create file (" + std::strerror(errno) +
                               ")");
  }
  /// The stream to write to.
  std::ostream& stream() { return out_; }
  /// Flushes, closes and renames the temporary file onto the target; throws on any I/O error.
  void commit() {
    out_.flush();
    const bool ok = static_cast<bool>(out_);
    out_.close();
    if (!ok || out_.fail()) throw std::runtime_error(file_.path() + ": write failed");
    file_.commit();
  }
  /// The final path.
  const std::string& path() const { return file_.path(); }

 private:
  AtomicFile file_;  // declared first: destroyed after the stream is closed
  std::ofstream out_;
};

/// Writes `bytes` to `path` atomically.
inline void write_file_atomic(const std::string& path, const std::string& bytes) {
  AtomicOfstream out(path);
  out.stream().write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.commit();
}

}  // namespace dynobs::util
