#include "render/filmstrip.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

namespace switchopt::render {

Image TileGrid(const std::vector<Image>& frames, int columns, int gap_px) {
  if (frames.empty()) throw std::invalid_argument("TileGrid: no frames");
  if (columns < 1) throw std::invalid_argument("TileGrid: columns must be >= 1, got " + std::to_string(columns));
  if (gap_px < 0) throw std::invalid_argument("TileGrid: gap_px must be >= 0, got " + std::to_string(gap_px));
  const int n = static_cast<int>(frames.size());
  const int cols = std::min(columns, n);
  const int rows = (n + cols - 1) / cols;
  std::vector<int> col_w(cols, 0), row_h(rows, 0);
  for (int i = 0; i < n; ++i) {
    const Image& f = frames[i];
    if (f.width < 0 || f.height < 0 || f.rgb.size() != static_cast<size_t>(f.width) * f.height * 3) {
      throw std::invalid_argument("TileGrid: frame " + std::to_string(i) + " has inconsistent size");
    }
    col_w[i % cols] = std::max(col_w[i % cols], f.width);
    row_h[i / cols] = std::max(row_h[i / cols], f.height);
  }
  // Cell origins (top-left) in the output.
  std::vector<int> x0(cols, 0), y0(rows, 0);
  for (int c = 1; c < cols; ++c) x0[c] = x0[c - 1] + col_w[c - 1] + gap_px;
  for (int r = 1; r < rows; ++r) y0[r] = y0[r - 1] + row_h[r - 1] + gap_px;

  Image out;
  out.width = x0[cols - 1] + col_w[cols - 1];
  out.height = y0[rows - 1] + row_h[rows - 1];
  out.rgb.assign(static_cast<size_t>(out.width) * out.height * 3, 255);  // white background
  for (int i = 0; i < n; ++i) {
    const Image& f = frames[i];
    for (int y = 0; y < f.height; ++y) {
      std::memcpy(out.Pixel(x0[i % cols], y0[i / cols] + y), f.Pixel(0, y), static_cast<size_t>(f.width) * 3);
    }
  }
  return out;
}

Image TileRow(const std::vector<Image>& frames, int gap_px) {
  return TileGrid(frames, std::max<int>(1, static_cast<int>(frames.size())), gap_px);
}

}  // namespace switchopt::render
