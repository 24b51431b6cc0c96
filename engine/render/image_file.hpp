#pragma once
// PNG files of rendered images, written atomically (a crash never leaves half a file).
#include <filesystem>
#include <opencv2/core.hpp>

namespace tactus::render {

// Encodes `bgr` as PNG and writes it atomically. Throws InputError naming the path on failure
// (including a path that does not end in .png).
void write_png(const std::filesystem::path& path, const cv::Mat& bgr);

}  // namespace tactus::render
