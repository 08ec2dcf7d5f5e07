// Contact sheets: many same-sized images side by side, each with a text label,
// for looking at a parameter sweep at a glance.
//
// Layout: `columns` tiles per row (0 = ceil(sqrt(count))), row-major in the order
// the tiles are placed, a `gap_px` white margin around every tile, and under each
// tile a strip of `label_lines` text lines. When the sheet would be wider than
// max_width_px the tiles are scaled down (area averaging), never up.
// The sheet is a 4-channel RGBA plane, linear, opaque (alpha 1), white ground:
// ready for gbuffer::write_image. A Mask tile (1 channel coverage) is drawn as
// black ink on white (value 1 - coverage); an Image tile (4 channels, premultiplied)
// is composited over white. Labels are black, anti-aliased, shrunk to fit the tile width.
#pragma once

#include <inkwell/gbuffer/plane.h>
#include <inkwell/gbuffer/status.h>

#include <string>
#include <vector>

namespace inkwell::filters {

struct ContactSheetParams {
  int max_width_px = 4096;  // widest sheet before tiles are scaled down, pixels; >= 64
  int columns = 0;          // tiles per row; 0 = ceil(sqrt(count))
  int gap_px = 6;           // white margin between and around tiles, pixels; [0, 256]
  int label_lines = 1;      // text lines under each tile; [0, 16]
  int line_height_px = 16;  // height of one label line, pixels; [8, 128]
};

struct SheetLayout {
  int count = 0, columns = 0, rows = 0;
  int tile_width = 0, tile_height = 0;  ///< after scaling, pixels
  int label_height = 0;                 ///< label strip under each tile, pixels
  int gap = 0;
  int width = 0, height = 0;            ///< whole sheet, pixels
  double scale = 1;                     ///< tile_width / source width, (0, 1]
};

/// Where `count` tiles of source size width x height go. Usage error for empty sizes or bad params. O(1).
Expected<SheetLayout> plan_sheet(int count, int width, int height, const ContactSheetParams& p = {});

/// A white, opaque RGBA sheet of the layout's size. O(sheet pixels).
PlaneF blank_sheet(const SheetLayout& layout);

/// Draw tile number `index` (source size as planned; 1 or 4 channels) and its label lines
/// into `sheet`. Usage error for a wrong index, size or channel count. Cost: O(tile pixels).
Status place_tile(PlaneF& sheet, const SheetLayout& layout, int index, const PlaneF& tile,
                  const std::vector<std::string>& label_lines);

}  // namespace inkwell::filters
