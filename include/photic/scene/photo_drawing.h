// Drawings from photographs (issue 10, point 5; the dissertation's pencil
// drawings of 2D images): the photograph's edge chains (photo/edges.h) stand
// in for a frame's visible lines — through the strokes stage when the scene
// enables it — then the style stage makes them DBSC bodies in the scene's
// medium on paper, as for a model.
#pragma once
#include "photic/core/RasterImage.h"
#include "photic/photo/edges.h"
#include "photic/scene/pipeline.h"

namespace photic {

// The level a photograph's edge chains are drawn at when the strokes stage
// is off: one layer, "edges".
inline constexpr int kEdgeChainLevel = -1;

// The drawing of `photo` at the scene's output size (the photograph is
// stretched to it; callers keep its aspect). Reads scene.strokes (when
// enabled, the chains are cut into strokes), scene.style (always applied:
// a photograph has no clean lines to fall back on) and scene.output. The
// layers are "edges" (strokes off) or the strokes levels, coloured by
// scene.strokes.style. result.frame holds the strokes and bodies; timings
// "edges", "strokes", "style", "media". Throws ParameterError for bad
// parameters.
RenderResult drawPhotograph(const RasterImage& photo, const Scene& scene, const EdgeParameters& edges);

}  // namespace photic
