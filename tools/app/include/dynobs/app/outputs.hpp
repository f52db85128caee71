// Inputs are never outputs: every command lists the paths it reads and writes in one OutputPlan
// and checks them together before it starts (README "Trust and limits"). An output must not be,
// or lie inside, an input; an input must not lie inside an output directory; two outputs must not
// be the same path or lie inside one another; an output file's directory must exist. A directory
// the command fills must be new or empty — unless forced. It is written under a temporary name
// beside it (StagedDirectory) and renamed into place when complete, replacing the old contents
// whole: a result is never mixed with an older one, and a failed run leaves the old one intact.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace dynobs::app {

/// A refused path; what() names the flag, the path and the conflict.
struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The paths one command reads and writes.
class OutputPlan {
 public:
  /// An input file or directory, named by its flag in messages (e.g. "DIR", "--gt"); "" ignored.
  OutputPlan& input(const std::string& flag, const std::string& path);
  /// An output file, replaced whole; "" ignored.
  OutputPlan& file(const std::string& flag, const std::string& path);
  /// An output directory the command fills (through a StagedDirectory): new or empty, or replaced
  /// whole when forced; "" ignored.
  OutputPlan& directory(const std::string& flag, const std::string& path);
  /// A directory that receives output files (listed with file()) beside others it keeps:
  /// created if absent, never emptied; "" ignored.
  OutputPlan& destination(const std::string& flag, const std::string& path);
  /// Every path of `other` added to this plan.
  OutputPlan& merge(const OutputPlan& other);

  /// Throws OutputError for the first conflict; touches nothing on disk.
  void check() const;
  /// check(), then readies each directory: a destination() is created if absent; a non-empty
  /// directory() is refused unless `force`, and never forced if it is the file-system root, the
  /// home directory, the working directory or one of its parents. Nothing is removed here.
  void prepare(bool force) const;

 private:
  enum class Kind { Input, File, Directory, Destination };
  struct Entry {
    Kind kind;
    std::string flag, path;
  };
  std::vector<Entry> entries_;
  OutputPlan& add(Kind kind, const std::string& flag, const std::string& path);
};

/// An output directory written under a temporary name in its parent (".NAME.partial-PID-N") and
/// renamed to its final path by commit(), which replaces whatever the final path held (an empty
/// directory, or the contents prepare() allowed with --force). Not committed — an error, a crash
/// of the step — the temporary directory is removed and the final path is left as it was.
class StagedDirectory {
 public:
  /// `final_path` "" makes an inactive stage (path() is "", commit() does nothing).
  explicit StagedDirectory(const std::string& final_path);
  ~StagedDirectory();
  StagedDirectory(const StagedDirectory&) = delete;
  StagedDirectory& operator=(const StagedDirectory&) = delete;

  /// Where to write: the temporary directory (created), or "".
  const std::string& path() const { return stage_; }
  /// Moves the temporary directory to the final path, replacing the old one whole.
  void commit();

 private:
  std::string final_, stage_;
  bool committed_ = false;
};

}  // namespace dynobs::app
