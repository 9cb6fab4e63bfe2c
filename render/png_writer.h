// Writes an Image to a PNG file (8-bit RGB, no alpha).
//
// The bytes are deterministic for a given image and libpng/zlib build: fixed compression level
// and filter set, and no tIME or other metadata chunks. This lets tests compare renders by file
// bytes.
#pragma once

#include <string>

#include "render/image.h"

namespace switchopt::render {

// Throws std::runtime_error with a one-line message "WritePng(<path>): <reason>" if the image is
// malformed (size mismatch, empty) or the file cannot be opened/written. A partially written file
// is removed.
void WritePng(const std::string& path, const Image& image);

}  // namespace switchopt::render
