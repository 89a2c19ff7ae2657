// The viewport's picture of the lines: cairo's rendering (photic::rasterize,
// the PNG exporter's rasteriser) of the pipeline's Drawing at the view's
// size, limited to the lines' bounding box. Made right after each view
// render, on the same (worker) thread, so it overlaps the OpenGL mesh pass.
#pragma once
#include "photic/output/Drawing.h"

namespace photic::gui {

struct LineOverlay {
  RasterImage image;  // straight alpha, transparent where no line is; empty when there are no lines
  int x = 0, y = 0;   // where its top-left pixel lies in the view
  double ms = 0;      // time it took
};

LineOverlay rasterizeLines(const Drawing& drawing);

}  // namespace photic::gui
