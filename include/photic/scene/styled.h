// The style stage's place in a frame (docs/style.md): the frame's visible
// lines, or the strokes stage's strokes, as disk B-spline bodies (stroke
// modifiers, thickness schemes, the DBSC fit, SPEC 5.1–5.5) with their exact
// outlines, and, for media other than ink, each layer's marks rendered on
// paper (SPEC 5.6). RenderSession::render runs it after the strokes stage;
// composeDrawing (frame.h) draws what it made.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "photic/core/RasterImage.h"
#include "photic/dbsc/bspline.h"
#include "photic/dbsc/outline.h"
#include "photic/geometry/Geometry.h"
#include "photic/scene/Scene.h"

namespace photic {

struct Frame;

// One body: its DBSC, its outline (closed contours of cubic Béziers, fitted
// within the scene's tolerance) and what the look reads.
struct StyledStroke {
  DiskBSpline curve;
  std::vector<BezierContour> outline;
  LineType type = LineType::Pel;
  int level = -1;        // strokes level; -1: a plain visible line
  int source = -1;       // the stroke's index in the StrokeSet, or the piece's in its type's visible pieces
  double strength = 0;   // the source line's strength (fading by strength)
  int round = 0;         // sketchy round of a stroke (colour by stroke counts round 0)
};

// The bodies that replace one drawing layer's polylines (same name).
struct StyledLayer {
  std::string name;
  std::vector<StyledStroke> strokes;
};

struct StyleStats {
  std::size_t inputs = 0, bodies = 0, controlDisks = 0, mediaStrokes = 0;
  double bodiesMs = 0, fitMs = 0, outlineMs = 0, mediaMs = 0;
};

struct StyledFrame {
  std::vector<StyledLayer> layers;
  StyleStats stats;
};

// The look of one stroke after the overrides (Scene.h: StyleOverride): the
// first matching override sets each field it gives.
struct StrokeLook {
  Medium medium = Medium::Ink;
  std::string color;  // empty: the layer's
  double opacity = 1, widthFactor = 1, pressure = 1;
  PencilGrade grade = PencilGrade::HB;
};
StrokeLook strokeLook(const SceneStyle& style, LineType type, int level);

// The bodies of a frame: for every type drawn by its visible lines, its
// visible pieces; with frame.strokes, the strokes of the stroked types. The
// frame's brightness (Frame::brightness) feeds the isophote scheme. Reads
// scene.style (thickness, modifiers, tolerance, seed, overrides' width
// factors), scene.strokes (which types are stroked, hidden levels, layer
// names) and the output size. Throws ParameterError for bad parameters.
StyledFrame styleFrame(const Frame& frame, const Scene& scene);

// What styleFrame's result depends on: the pieces and strokes it reads (held,
// compared by identity), the brightness grid when the isophote scheme reads
// it, the size, and the scene fields above.
struct StyleKey {
  std::vector<std::shared_ptr<const void>> inputs;
  int width = 0, height = 0;
  SceneStyle style;
  SceneStrokes strokes;
  bool operator==(const StyleKey&) const = default;
};
StyleKey styleKey(const Frame& frame, const Scene& scene);

// The media images of a styled frame: one straight-alpha image per layer
// holding a stroke in a medium other than ink (every stroke of that layer
// rendered in its medium, in order), and the paper background when the
// scene's paper is visible and some layer has media. `paperTile` is the
// scene's paper image when it names one (the caller reads the file).
struct MediaLayers {
  std::vector<std::pair<std::string, std::shared_ptr<const RasterImage>>> images;  // layer name → image
  std::shared_ptr<const RasterImage> paper;
};
MediaLayers renderMediaLayers(const StyledFrame& styled, const Frame& frame, const Scene& scene,
                              const RasterImage* paperTile, StyleStats* stats = nullptr);

// Whether any layer of the frame draws in a medium other than ink.
bool hasMedia(const StyledFrame& styled, const Scene& scene);

// Lambert brightness under the scene's main light at the frame's size, one
// sample per pixel centre, in [0, 1], -1 where no surface is: the shading
// whose isophotes the isophote scheme measures (Goodwin et al. 2007).
std::vector<float> surfaceBrightness(const Geometry& geometry, const Camera& camera, int width, int height,
                                     MainLight main);

// The whole stage for one frame, nothing cached: the brightness when the
// isophote scheme reads it, the bodies, and the media (the paper tile read
// from scene.style.paper.image). What the GUI's worker runs; RenderSession
// runs the same steps with a cache for each.
struct StyleResult {
  std::shared_ptr<const std::vector<float>> brightness;
  std::shared_ptr<const StyledFrame> styled;
  std::shared_ptr<const MediaLayers> media;  // null without media
  StyleStats stats;
};
StyleResult runStyle(const Frame& frame, const Scene& scene, const Geometry& geometry);

}  // namespace photic
