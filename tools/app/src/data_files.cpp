#include "dynobs/app/data_files.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>

#include "dynobs/util/text.hpp"

namespace fs = std::filesystem;

namespace dynobs::app {

std::vector<std::string> data_dirs() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  const fs::path dir = exe.parent_path();
  return {(dir.parent_path() / "share" / "dynobs").string(), (dir / "share" / "dynobs").string()};
}

std::vector<std::string> scenario_dirs() {
  std::vector<std::string> out;
  if (const char* env = std::getenv("DYNOBS_SCENARIO_PATH"))
    for (auto& d : text::split_list(env, ':')) out.push_back(std::move(d));
  for (const auto& d : data_dirs()) out.push_back((fs::path(d) / "scenarios").string());
  return out;
}

std::vector<ScenarioEntry> list_scenarios() {
  std::vector<ScenarioEntry> out;
  std::set<std::string> seen;
  std::error_code ec;
  for (const auto& dir : scenario_dirs()) {
    std::vector<ScenarioEntry> here;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
      const fs::path& p = it->path();
      if (p.extension() != ".yaml" || !fs::is_regular_file(p, ec)) continue;
      ScenarioEntry e{p.stem().string(), p.string(), ""};
      std::ifstream in(p);
      std::string line;
      if (std::getline(in, line) && text::starts_with(line, "#"))
        e.summary = std::string(text::trim(line.substr(1)));
      here.push_back(std::move(e));
    }
    std::sort(here.begin(), here.end(),
              [](const ScenarioEntry& a, const ScenarioEntry& b) { return a.name < b.name; });
    for (auto& e : here)
      if (seen.insert(e.name).second) out.push_back(std::move(e));
    ec.clear();
  }
  return out;
}

std::string find_data_file(const std::string& name) {
  std::error_code ec;
  for (const auto& d : data_dirs())
    if (fs::exists(fs::path(d) / name, ec)) return (fs::path(d) / name).string();
  return "";
}

}  // namespace dynobs::app
