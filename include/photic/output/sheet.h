// A labelled grid of images: the comparison figures of the dissertation put
// the shaded model and each line type of one view side by side, each panel
// named underneath. This is the pure compositing part (no scene, no mesh):
// panels in, one opaque RasterImage out. docs/comparison-sheet.md.
#pragma once
#include <string>
#include <vector>

#include "photic/output/Drawing.h"

namespace photic {

struct SheetPanel {
  RasterImage image;  // any size >= 1; straight alpha is composited over the background
  std::string label;  // UTF-8, drawn centred in the strip under (or above) the panel
  // Drawn centred over the panel itself, wrapped to its width: says why a
  // panel is empty or failed ("no lines in this view", "failed: ...").
  std::string note;
};

enum class LabelPlacement { Below, Above };

struct SheetStyle {
  int margin = 16;  // pixels between the sheet's border and the grid
  int gutter = 12;  // pixels between neighbouring cells, both ways
  LabelPlacement placement = LabelPlacement::Below;
  // Label text size in pixels: max(minLabelSize, round(cell height × labelScale)),
  // so the labels stay readable next to the panels at any panel size.
  double labelScale = 1.0 / 24;
  int minLabelSize = 12;
  std::string textColor = "#333333";   // labels and notes, "#rrggbb"
  std::string background = "#ffffff";  // sheet, margins and the empty part of small panels
};

// Where everything lies on the sheet, in pixels from the top-left. Every cell
// is as large as the largest panel (cellWidth × cellHeight); a smaller panel
// is centred in its cell. Cells go row-major: panel k is in row k / columns,
// column k % columns. The label strip (labelHeight tall) is part of each cell
// row; it is 0 tall when no panel has a label.
struct SheetLayout {
  struct Rect {
    int x = 0, y = 0, width = 0, height = 0;
  };
  int columns = 0, rows = 0;
  int cellWidth = 0, cellHeight = 0;
  int labelHeight = 0;
  int fontSize = 0;  // the label size before any shrinking to fit a long label
  int margin = 0, gutter = 0;
  LabelPlacement placement = LabelPlacement::Below;
  int width = 0, height = 0;  // the whole sheet

  Rect cell(int k) const;   // the panel area of cell k (cellWidth × cellHeight)
  Rect label(int k) const;  // the label strip of cell k (cellWidth × labelHeight)
};

// The layout composeSheet uses. columns = 0 picks ceil(sqrt(n)) columns (a
// near-square grid); more columns than panels are cut to the panel count.
// Throws ParameterError for no panels, columns < 0, a panel of size < 1 or
// whose rgba does not hold 4 bytes per pixel, a bad style value, or a sheet
// side above 16384 pixels (the raster writers' limit).
SheetLayout sheetLayout(const std::vector<SheetPanel>& panels, int columns, const SheetStyle& style = {});

// The sheet: background, each panel composited into its cell, labels and
// notes drawn with cairo's text API in DejaVu Sans (the font install-deps
// installs; fontconfig substitutes a sans font where it is missing). A label
// too wide for its cell is first set smaller, then shortened with "...".
// The result is opaque. Throws what sheetLayout throws.
RasterImage composeSheet(const std::vector<SheetPanel>& panels, int columns = 0, const SheetStyle& style = {});

}  // namespace photic
