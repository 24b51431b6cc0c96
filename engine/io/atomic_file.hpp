#pragma once
// Saves that a crash or kill can never leave half-written: write a temporary file beside the
// target, flush it to disk, then rename it over the target.
#include <filesystem>
#include <string_view>

namespace tactus::io {

// Writes `content` to `path` atomically. Throws InputError naming the path when it cannot.
void write_file_atomic(const std::filesystem::path& path, std::string_view content);

// Reads a whole file; throws InputError naming the path when it cannot.
std::string read_file(const std::filesystem::path& path);

}  // namespace tactus::io
