// Whole-file writes that never leave a half-written file: write to a temporary name in the same
// directory, then rename over the target (atomic on POSIX file systems).
#pragma once

#include <fstream>
#include <string>

#include "dynobs/util/file.hpp"

namespace dynobs::io {

/// Writes `bytes` to `path` atomically (temp file in the same directory, then rename).
void write_file_atomic(const std::string& path, const std::string& bytes);

/// Reads a whole file into a string; throws naming the file if it cannot be read.
using util::read_file;

/// A stream to a temporary file that replaces `path` on commit(); if destroyed without commit()
/// (e.g. during stack unwinding) the temporary file is removed and `path` is left untouched.
class AtomicOfstream {
 public:
  /// Opens a temporary file next to `path`; throws naming `path` on failure.
  explicit AtomicOfstream(std::string path);
  ~AtomicOfstream();
  AtomicOfstream(const AtomicOfstream&) = delete;
  AtomicOfstream& operator=(const AtomicOfstream&) = delete;

  /// The stream to write to (binary mode).
  std::ostream& stream() { return out_; }
  /// Flushes, closes and renames the temporary file onto the target; throws on any I/O error.
  void commit();
  /// The final path.
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::string temp_;
  std::ofstream out_;
  bool committed_ = false;
};

}  // namespace dynobs::io
