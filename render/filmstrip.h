// Tiles several images into one (a filmstrip of keyframes, a grid of trials).
// Gaps and any area not covered by a frame are white. Frames may differ in size; each one is
// placed at the top-left of its cell, cells being as large as the largest frame in their
// row (height) / column (width).
#pragma once

#include <vector>

#include "render/image.h"

namespace switchopt::render {

// Frames side by side, left to right, gap_px white pixels between neighbours.
// Throws std::invalid_argument if frames is empty, gap_px < 0 or a frame's rgb size is wrong.
Image TileRow(const std::vector<Image>& frames, int gap_px);

// Frames in row-major order, `columns` per row (the last row may be incomplete), gap_px white
// pixels between neighbouring cells in both directions. Same errors as TileRow, plus columns < 1.
Image TileGrid(const std::vector<Image>& frames, int columns, int gap_px);

}  // namespace switchopt::render
