// The kept frame: everything the line stages produced for one view, in one
// place, so that later stages (strokes, media, example shading) and a
// restyle start from it without going back to 3D. RenderSession::render
// computes it (reusing what the scene's changes leave valid, pipeline.h) and
// composeDrawing turns it and the scene's styles into a Drawing.
#pragma once
#include <memory>
#include <vector>

#include "photic/core/Camera.h"
#include "photic/lines/LineSet.h"
#include "photic/mesh/TriMesh.h"
#include "photic/output/Drawing.h"
#include "photic/scene/Scene.h"
#include "photic/strokes/strokes.h"
#include "photic/visibility/visibility.h"

namespace photic {

struct StyledFrame;
struct MediaLayers;

struct LineTypeStats {
  LineType type = LineType::Pel;
  std::size_t candidates = 0;      // polylines found before the strength threshold
  std::size_t polylines = 0;       // kept after the threshold
  std::size_t visiblePieces = 0;   // after splitting by visibility
  std::size_t hiddenPieces = 0;
  std::size_t vertices = 0;        // line vertices of the kept polylines
  double threshold = 0;            // the resolved absolute strength threshold
  double visibleLengthModel = 0, hiddenLengthModel = 0;  // model units
  double visibleLengthPixels = 0, hiddenLengthPixels = 0;
};

// One line type of a frame. Shared: a frame that reuses a cached stage holds
// the same data as the frame before it, without a copy.
struct FrameLines {
  LineType type = LineType::Pel;
  std::shared_ptr<const LineSet> lines;       // extracted and thresholded, working space
  std::shared_ptr<const VisibleLines> split;  // its visible and hidden pieces, with their origins
};

struct Frame {
  Camera camera;                  // working space
  Projector projector;            // working space → pixels at the scene's output size
  MeshTransform transform;        // working space → model units
  std::vector<FrameLines> lines;  // the enabled types, in sceneLineTypes() order
  std::shared_ptr<const RasterImage> shading;  // the shaded underlay, when the scene asks for one
  // The strokes stage's result when the scene enables it: the visible lines
  // of scene.strokes' types cut into strokes (pixels at the output size).
  std::shared_ptr<const StrokeSet> strokes;
  // The style stage's result when the scene enables it (styled.h): bodies
  // and outlines per layer, and the media images and paper of the layers in
  // a medium other than ink.
  std::shared_ptr<const StyledFrame> styled{};
  std::shared_ptr<const MediaLayers> media{};
  // Lambert brightness of the surface at the output size (row-major, in
  // [0, 1], -1 off the surface), when the style's isophote scheme reads it.
  std::shared_ptr<const std::vector<float>> brightness{};
};

// The strokes stage's input: every visible piece of the frame's types that
// `parameters` cuts into strokes (cutsIntoStrokes), projected with frame.projector, with
// per point its view depth and density and the source line's strength.
// Under perspective a piece is cut where it passes behind the eye.
std::vector<StrokeInputLine> strokeInputs(const Frame& frame, const StrokeParameters& parameters);

// What the strokes stage's result depends on for a frame: the visible pieces
// of the stroked types (held, so that comparing their identity is safe; a
// new view makes new pieces, so the view is in them), the output size and
// the parameters but for the style-only ones (opacity and colour by stroke
// are applied by strokeLayers, so their edits only recompose). The render
// session and the GUI's worker both key on it.
struct StrokesKey {
  std::vector<std::shared_ptr<const VisibleLines>> pieces;
  int width = 0, height = 0;
  StrokeParameters parameters;
  bool operator==(const StrokesKey&) const = default;
};
StrokesKey strokesKey(const Frame& frame, const StrokeParameters& parameters);

// The stroke layers of a frame: one per level ("strokes K=90"; the baseline's
// "strokes curvature-breaks"), or per level and source type with
// strokes.layerPerType ("strokes K=90 contours"), coarse levels first.
std::vector<DrawingLayer> strokeLayers(const StrokeSet& strokes, const SceneStrokes& settings);

// Styles → Drawing: each type's pieces projected with frame.projector, faded
// by strength where the type asks (strengthOpacity), hidden layers (when
// scene.output.hiddenLines) below the visible ones, the shading as underlay.
// With frame.strokes, the visible layers of the stroked types are replaced by
// the stroke layers, drawn above every line layer. With frame.styled, every
// styled layer's polylines are replaced by its bodies' filled outlines (and
// media image), the paper drawn under everything (styled.h).
// Reads only the styles, fading and output flags of `scene`; the lines are
// the frame's. Fills one LineTypeStats per frame type when `stats` is given.
Drawing composeDrawing(const Frame& frame, const Scene& scene, std::vector<LineTypeStats>* stats = nullptr);

// The opacity a line gets when its type fades by strength: the strength S
// relative to a reference T, the applied absolute threshold (or, with no
// threshold, the median strength of the frame's lines):
//   opacity = clamp(0.25 + 0.75 · (S − T) / (3T), 0.25, 1),
// so a line at the threshold is drawn at a quarter, one of 4T or more solid.
double strengthOpacity(double strength, double reference);

}  // namespace photic
