#include "dynobs/app/outputs.hpp"

#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>

namespace fs = std::filesystem;

namespace dynobs::app {

namespace {

/// The absolute path with links resolved as far as the path exists, and "." / ".." removed.
fs::path resolve(const std::string& path) {
  std::error_code ec;
  const fs::path abs = fs::absolute(path, ec);
  if (ec) return fs::path(path).lexically_normal();
  fs::path p = fs::weakly_canonical(abs, ec);
  if (ec) p = abs.lexically_normal();
  // weakly_canonical keeps a trailing separator ("a/b/"): drop it so that paths compare equal.
  if (!p.has_filename() && p.has_parent_path() && p != p.root_path()) p = p.parent_path();
  return p;
}

/// True if `inner` is `outer` or lies inside it (both resolved).
bool within(const fs::path& inner, const fs::path& outer) {
  auto i = inner.begin();
  for (auto o = outer.begin(); o != outer.end(); ++o, ++i) {
    if (o->empty()) continue;  // a trailing separator
    if (i == inner.end() || *i != *o) return false;
  }
  return true;
}

/// True if both paths exist and are the same file (e.g. hard links, or links to one file).
bool same_file(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  return fs::exists(a, ec) && fs::exists(b, ec) && fs::equivalent(a, b, ec) && !ec;
}

std::string named(const std::string& flag, const std::string& path) {
  return flag + " " + path;
}

}  // namespace

OutputPlan& OutputPlan::add(Kind kind, const std::string& flag, const std::string& path) {
  if (!path.empty()) entries_.push_back(Entry{kind, flag, path});
  return *this;
}

OutputPlan& OutputPlan::input(const std::string& flag, const std::string& path) {
  return add(Kind::Input, flag, path);
}
OutputPlan& OutputPlan::file(const std::string& flag, const std::string& path) {
  return add(Kind::File, flag, path);
}
OutputPlan& OutputPlan::directory(const std::string& flag, const std::string& path) {
  return add(Kind::Directory, flag, path);
}
OutputPlan& OutputPlan::destination(const std::string& flag, const std::string& path) {
  return add(Kind::Destination, flag, path);
}
OutputPlan& OutputPlan::merge(const OutputPlan& other) {
  for (const Entry& e : other.entries_) entries_.push_back(e);
  return *this;
}

void OutputPlan::check() const {
  struct Resolved {
    const Entry* e;
    fs::path p;
  };
  std::vector<Resolved> inputs, outputs;
  for (const Entry& e : entries_)
    (e.kind == Kind::Input ? inputs : outputs).push_back(Resolved{&e, resolve(e.path)});
  const auto fail = [](const Entry& e, const std::string& why) {
    throw OutputError(named(e.flag, e.path) + ": refused: " + why);
  };
  std::error_code ec;
  for (const Resolved& o : outputs) {
    for (const Resolved& i : inputs) {
      if (o.p == i.p || same_file(o.p, i.p))
        fail(*o.e, "it is the input " + named(i.e->flag, i.e->path) +
                       " (an output never overwrites an input)");
      if (within(o.p, i.p))
        fail(*o.e, "it lies inside the input " + named(i.e->flag, i.e->path) +
                       " (an output never goes into an input)");
      if (o.e->kind == Kind::Directory && within(i.p, o.p))
        fail(*o.e,
             "the input " + named(i.e->flag, i.e->path) + " lies inside this output directory");
    }
  }
  for (std::size_t a = 0; a < outputs.size(); ++a) {
    for (std::size_t b = a + 1; b < outputs.size(); ++b) {
      const Resolved &x = outputs[a], &y = outputs[b];
      if (x.p == y.p || same_file(x.p, y.p))
        fail(*y.e, "it is also the output " + named(x.e->flag, x.e->path));
      const bool x_clears = x.e->kind == Kind::Directory, y_clears = y.e->kind == Kind::Directory;
      if ((x_clears && within(y.p, x.p)) || (y_clears && within(x.p, y.p)))
        fail(*y.e, "it lies inside, or holds, the output directory " +
                       named((x_clears ? x : y).e->flag, (x_clears ? x : y).e->path));
    }
  }
  for (const Resolved& o : outputs) {
    const bool exists = fs::exists(o.p, ec);
    if (o.e->kind == Kind::File) {
      if (exists && fs::is_directory(o.p, ec)) fail(*o.e, "it is a directory");
      const fs::path dir = o.p.parent_path();
      bool made = false;  // the directory is one this plan creates
      for (const Resolved& d : outputs)
        if (d.e->kind != Kind::File && within(dir, d.p)) made = true;
      if (!made && !fs::is_directory(dir, ec))
        fail(*o.e, "directory " + dir.string() + " does not exist");
    } else if (exists && !fs::is_directory(o.p, ec)) {
      fail(*o.e, "it exists and is not a directory");
    }
  }
}

void OutputPlan::prepare(bool force) const {
  check();
  std::error_code ec;
  const fs::path cwd = resolve(".");
  const char* home = std::getenv("HOME");
  for (const Entry& e : entries_) {
    if (e.kind != Kind::Directory && e.kind != Kind::Destination) continue;
    const fs::path p = resolve(e.path);
    if (e.kind == Kind::Directory) {
      if (!fs::is_directory(p, ec) || fs::is_empty(p, ec)) continue;
      std::string first;
      for (const auto& entry : fs::directory_iterator(p, ec)) {
        first = entry.path().filename().string();
        break;
      }
      if (!force)
        throw OutputError(named(e.flag, e.path) +
                          ": refused: the directory is not empty (it holds '" + first +
                          "'); name a new directory, or add --force to replace its contents");
      if (p == p.root_path() || (home && *home && p == resolve(home)) || within(cwd, p))
        throw OutputError(named(e.flag, e.path) +
                          ": refused: --force would replace the file-system root, the home "
                          "directory or the working directory (or one that holds it)");
      continue;
    }
    fs::create_directories(p, ec);
    if (ec)
      throw OutputError(named(e.flag, e.path) + ": cannot create the directory (" + ec.message() +
                        ")");
  }
}

namespace {

/// A path beside `final_path` that does not exist yet: PARENT/.NAME.TAG-PID-N.
fs::path sibling(const fs::path& final_path, const std::string& tag) {
  static std::atomic<unsigned> counter{0};
  std::error_code ec;
  for (;;) {
    const fs::path p =
        final_path.parent_path() / ("." + final_path.filename().string() + "." + tag + "-" +
                                    std::to_string(::getpid()) + "-" + std::to_string(counter++));
    if (!fs::exists(p, ec)) return p;
  }
}

}  // namespace

StagedDirectory::StagedDirectory(const std::string& final_path) {
  if (final_path.empty()) return;
  const fs::path f = resolve(final_path);
  std::error_code ec;
  fs::create_directories(f.parent_path(), ec);
  const fs::path stage = sibling(f, "partial");
  if (!fs::create_directory(stage, ec) || ec)
    throw OutputError(final_path + ": cannot create the temporary directory " + stage.string() +
                      " (" + ec.message() + ")");
  final_ = f.string();
  stage_ = stage.string();
}

StagedDirectory::~StagedDirectory() {
  if (stage_.empty() || committed_) return;
  std::error_code ec;
  fs::remove_all(stage_, ec);
}

void StagedDirectory::commit() {
  if (stage_.empty() || committed_) return;
  std::error_code ec;
  fs::path old;
  if (fs::exists(fs::symlink_status(final_, ec))) {
    old = sibling(final_, "old");
    fs::rename(final_, old);  // throws, leaving everything as it was
  }
  try {
    fs::rename(stage_, final_);
  } catch (...) {
    if (!old.empty()) fs::rename(old, final_, ec);  // put the old result back
    throw;
  }
  committed_ = true;
  if (!old.empty()) fs::remove_all(old, ec);
}

}  // namespace dynobs::app
