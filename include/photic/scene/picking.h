// Picking and brush selection in a view of the scene (the GUI's light and
// brush tools, and the scripted tests that drive them). The view is the
// scene's camera on a viewport of width × height pixels, mapped exactly as
// Projector maps it, so a pixel of the window and of an export agree.
#pragma once
#include <optional>
#include <vector>

#include "photic/core/vec.h"
#include "photic/geometry/geodesic.h"
#include "photic/scene/pipeline.h"

namespace photic {

struct Viewport {
  int width = 0, height = 0;
};

// The surface point under `pixel` (nearest hit of the ray through it), in
// the session's cleaned mesh. Prepares the session (loads the mesh) if needed.
std::optional<SurfacePoint> pickSurface(RenderSession& session, const Scene& scene, Viewport viewport, Vec2 pixel);

// Vertices of the cleaned mesh that a round brush of `radiusPixels` around
// `pixel` paints: projected inside the disc, facing the viewer and not hidden
// (the same occlusion test as the lines). Sorted by index.
std::vector<int> brushVertices(RenderSession& session, const Scene& scene, Viewport viewport, Vec2 pixel,
                               double radiusPixels);

// Where a vertex region appears in the view: the pixel of its area-weighted
// centroid (for the script's and the UI's labels). Throws ParameterError on
// an empty region.
Vec2 regionCentroidPixel(RenderSession& session, const Scene& scene, Viewport viewport, const std::vector<int>& region);

}  // namespace photic
