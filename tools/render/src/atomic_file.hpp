// Temporary-name-then-rename helpers shared by the PNG and video writers. Internal.
#pragma once

#include <string>

namespace dynobs::render::detail {

/// A temporary name in the same directory as `path` (same file system, so rename is atomic).
std::string temp_name_for(const std::string& path);

/// Throws std::runtime_error("<who>: cannot write <path>: ...") unless `path`'s directory exists
/// and `path` is not a directory.
void check_writable_target(const std::string& who, const std::string& path);

/// Renames `from` to `to`; on failure removes `from` and throws std::runtime_error naming `to`.
void commit_file(const std::string& who, const std::string& from, const std::string& to);

}  // namespace dynobs::render::detail
