// Internal to scene/: what composeDrawing, the stroke layers and the style
// stage share about a frame's layers (their names, fading and colours), so
// the styled bodies land in the same layers as the polylines they replace.
#pragma once
#include <cstddef>
#include <string>

#include "photic/lines/LineSet.h"
#include "photic/scene/Scene.h"
#include "photic/strokes/strokes.h"

namespace photic {
struct Frame;
}

namespace photic::detail {

// The strength a fading type is measured against (frame.h: strengthOpacity):
// the applied absolute threshold, or without one the median strength of the
// frame's lines.
double fadeReference(const LineSet& set);

// A hue per stroke, golden-ratio apart so neighbours differ (colour by stroke).
std::string strokeColor(std::size_t i);

// The layer a stroke is drawn in: "strokes K=90" (the baseline: "strokes
// curvature-breaks"), with layerPerType "strokes K=90 contours".
std::string strokeLayerName(const StrokeSet& strokes, const Stroke& stroke, const SceneStrokes& settings);

// Whether the stroke's level is hidden (SceneStrokes::hiddenLevels).
bool levelHidden(const SceneStrokes& settings, int level);

// With frame.styled: the polylines of each styled layer replaced by its
// bodies' filled outlines (and its media image, frame.media), the paper
// under everything. composeDrawing's last step.
void applyStyledLayers(Drawing& drawing, const Frame& frame, const Scene& scene);

}  // namespace photic::detail
