#include "dynobs/app/draw.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <stdexcept>

namespace fs = std::filesystem;

namespace dynobs::app {

std::vector<std::string> draw_module_paths() {
  std::vector<std::string> out;
  if (const char* env = std::getenv("DYNOBS_DRAW_MODULE"); env && *env) out.emplace_back(env);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return out;
  const fs::path dir = exe.parent_path();
  out.push_back((dir / "libdynobs_draw.so").string());
  out.push_back(
      (dir.parent_path() / DYNOBS_INSTALL_LIBDIR / "dynobs" / "libdynobs_draw.so").string());
  return out;
}

namespace {

const DrawModule* load() {
  std::string tried;
  for (const auto& path : draw_module_paths()) {
    std::error_code ec;
    if (!fs::exists(path, ec)) {
      tried += "\n  " + path + ": not found";
      continue;
    }
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      const char* err = dlerror();
      tried += "\n  " + path + ": " + (err ? err : "cannot be loaded");
      continue;
    }
    using Entry = const DrawModule* (*)();
    const auto entry = reinterpret_cast<Entry>(dlsym(handle, "dynobs_draw_module"));
    const DrawModule* module = entry ? entry() : nullptr;
    if (module && module->abi == kDrawModuleAbi) return module;  // stays loaded
    tried += "\n  " + path + ": not a dynobs drawing module of this build";
    dlclose(handle);
  }
  throw std::runtime_error("the drawing module libdynobs_draw.so could not be loaded:" + tried);
}

}  // namespace

const DrawModule& draw_module() {
  static std::once_flag once;
  static const DrawModule* module = nullptr;
  std::call_once(once, [] { module = load(); });
  return *module;
}

}  // namespace dynobs::app
