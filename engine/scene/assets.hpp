#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace tactus::scene {

// The assets folder: $TACTUS_ASSETS_DIR if set, else the source tree's assets/ (compiled in).
std::filesystem::path assets_dir();

// Names (file stems) of the *.toml files in assets/<sub>, sorted.
std::vector<std::string> asset_names(const std::string& sub);

// Resolves NAME (a file stem in assets/<sub>) or a PATH to an existing .toml file. Throws
// InputError listing the known names when neither exists.
std::filesystem::path resolve_asset(const std::string& sub, const std::string& name_or_path,
                                    const std::string& what);

}  // namespace tactus::scene
