// Writing a picture as a PNG file: the one writer of sink.images and sink.trajectory (and the
// tools that write their pictures). OpenCV stays in the .cpp.
#pragma once

#include <filesystem>

#include "perspecta/image.hpp"

namespace perspecta::sinks {

// Writes `image` (BGR) to `file` as a PNG. Throws InvalidInput naming the file when it cannot
// be written (a missing folder, no permission), RuntimeFailure naming it when the image is
// empty (nothing to write: a mistake of the caller, not of the user's input).
void write_png(const std::filesystem::path& file, const ColorImage& image);

}  // namespace perspecta::sinks
