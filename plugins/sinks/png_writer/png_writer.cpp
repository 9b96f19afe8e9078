#include "perspecta/sinks/png_writer.hpp"

#include <opencv2/imgcodecs.hpp>

#include "perspecta/errors.hpp"
#include "perspecta/interop/opencv.hpp"

namespace perspecta::sinks {

void write_png(const std::filesystem::path& file, const ColorImage& image) {
  if (image.empty()) throw RuntimeFailure(file.string() + ": nothing to write (empty image)");
  bool ok = false;
  try {
    ok = cv::imwrite(file.string(), interop::as_mat(image));
  } catch (const cv::Exception& e) {
    throw InvalidInput(file.string() + ": cannot write the PNG: " + e.what());
  }
  if (!ok) throw InvalidInput(file.string() + ": cannot write the PNG");
}

}  // namespace perspecta::sinks
