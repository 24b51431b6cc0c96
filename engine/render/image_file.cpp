#include "engine/render/image_file.hpp"

#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "algorithms/common/error.hpp"
#include "engine/io/atomic_file.hpp"

namespace tactus::render {

void write_png(const std::filesystem::path& path, const cv::Mat& bgr) {
  std::string ext = path.extension().string();
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext != ".png") {
    throw InputError("image file '" + path.string() + "': the name must end in .png");
  }
  std::vector<unsigned char> bytes;
  if (bgr.empty() || !cv::imencode(".png", bgr, bytes)) {
    throw InputError("image file '" + path.string() + "': PNG encoding failed");
  }
  io::write_file_atomic(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

}  // namespace tactus::render
