#pragma once
// Saves that a crash or kill can never leave half-written: write a temporary file beside the
// target, flush it to disk, then rename it over the target.
#include <filesystem>
#include <string_view>

namespace tactus::io {

// Writes `content` to `path` atomically. Throws InputError naming the path when it cannot.
void write_file_atomic(const std::filesystem::path& path, std::string_view content);

// Test hook: true when the environment variable TACTUS_FAIL_WRITE is set and `path`'s file name
// contains its value (e.g. TACTUS_FAIL_WRITE=skill.json). Every write of a result goes through
// write_file_atomic or the RecordingWriter, which then fail as on a full disk (ENOSPC), so tests
// can make any one write fail where the machine does not allow a small tmpfs.
bool injected_write_failure(const std::filesystem::path& path);

// Reads a whole file; throws InputError naming the path when it cannot.
std::string read_file(const std::filesystem::path& path);

}  // namespace tactus::io
