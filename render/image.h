// An 8-bit RGB image in memory, the common currency of render/ (renderer output, PNG input,
// filmstrip tiles). Row 0 is the TOP row, as in PNG files; OpenGL's bottom-up rows are flipped
// by the renderer before an Image is handed out.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace switchopt::render {

struct Image {
  int width = 0;             // pixels
  int height = 0;            // pixels
  std::vector<uint8_t> rgb;  // width*height*3 bytes, row-major, row 0 = top, R,G,B per pixel

  // Byte offset of pixel (x, y), x to the right, y down from the top row. No bounds check.
  std::size_t Offset(int x, int y) const { return (static_cast<std::size_t>(y) * width + x) * 3; }
  const uint8_t* Pixel(int x, int y) const { return rgb.data() + Offset(x, y); }
  uint8_t* Pixel(int x, int y) { return rgb.data() + Offset(x, y); }
};

}  // namespace switchopt::render
