#include "engine/scene/assets.hpp"

#include <algorithm>
#include <cstdlib>

#include "algorithms/common/error.hpp"

namespace tactus::scene {

std::filesystem::path assets_dir() {
  if (const char* env = std::getenv("TACTUS_ASSETS_DIR"); env != nullptr && *env != '\0') return env;
  return TACTUS_DEFAULT_ASSETS_DIR;
}

std::vector<std::string> asset_names(const std::string& sub) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(assets_dir() / sub, ec)) {
    if (e.path().extension() == ".toml") names.push_back(e.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::filesystem::path resolve_asset(const std::string& sub, const std::string& name_or_path,
                                    const std::string& what) {
  const bool looks_like_path = name_or_path.find('/') != std::string::npos ||
                               name_or_path.ends_with(".toml");
  if (looks_like_path) {
    if (!std::filesystem::is_regular_file(name_or_path)) {
      throw InputError(what + " file '" + name_or_path + "' does not exist");
    }
    return name_or_path;
  }
  const auto p = assets_dir() / sub / (name_or_path + ".toml");
  if (std::filesystem::is_regular_file(p)) return p;
  std::string list;
  for (const auto& n : asset_names(sub)) list += (list.empty() ? "" : ", ") + n;
  throw InputError("unknown " + what + " '" + name_or_path + "' (known: " + list +
                   "; or give a path to a .toml file)");
}

}  // namespace tactus::scene
