// Reading the depth and colour images of RGB-D datasets (TUM RGB-D, ICL-NUIM): the file's
// structure is checked first (image_layout.hpp), then OpenCV decodes it from memory.
#pragma once

#include <filesystem>

#include "perspecta/image.hpp"

namespace perspecta::sensors {

// A 16-bit single-channel PNG in `units_per_metre` (e.g. 1000: millimetres) as metres;
// 0 stays 0 (no depth). Throws InvalidInput naming the file.
DepthImage read_depth_png(const std::filesystem::path& file, double units_per_metre);
// An 8-bit colour (or grey, or with alpha) PNG or JPEG as BGR. Throws InvalidInput naming the file.
ColorImage read_color_image(const std::filesystem::path& file);

}  // namespace perspecta::sensors
