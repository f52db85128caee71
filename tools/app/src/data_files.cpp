#include "dynobs/app/data_files.hpp"

#include <cstdlib>
#include <filesystem>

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

std::string find_data_file(const std::string& name) {
  std::error_code ec;
  for (const auto& d : data_dirs())
    if (fs::exists(fs::path(d) / name, ec)) return (fs::path(d) / name).string();
  return "";
}

}  // namespace dynobs::app
