// Everything needed to reproduce one drawing, as a plain value: the mesh, the
// camera and lights in the model's own coordinates (as the file on disk has
// them), the line types with their styles, and the output settings. The
// pipeline (pipeline.h) maps the model-space parts into the mesh's normalised
// working space, so a scene stays valid whatever normalisation the loader uses.
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include "photic/core/vec.h"
#include "photic/core/Camera.h"
#include "photic/lighting/lights.h"
#include "photic/lines/LineSet.h"
#include "photic/lines/extract.h"
#include "photic/lines/strength.h"
#include "photic/output/Drawing.h"
#include "photic/output/writers.h"
#include "photic/render/shading.h"
#include "photic/strokes/strokes.h"
#include "photic/style/media.h"
#include "photic/style/modifiers.h"
#include "photic/style/thickness.h"
#include "photic/visibility/visibility.h"
#include "photic/volume/volume.h"

namespace photic {

struct SceneMesh {
  std::string path;  // as usable from the current directory (scene files store it relative)
  bool rejectNonManifold = false;
  // Merge vertices at equal positions (MeshCleanOptions::weldCoincidentVertices).
  bool weldVertices = true;
  std::string sceneFile;  // the scene file the path came from (loadScene), named in load errors; not saved

  bool operator==(const SceneMesh&) const = default;
};

struct SceneGeometry {
  bool smoothNormals = false;
  double smoothingRadius = 0;  // MODEL units; 0 = automatic (2 × mean edge length)
  // σ of the curvature smoothing in mean edge lengths (GeometryOptions), 0 = off.
  double curvatureSmoothing = 0;

  bool operator==(const SceneGeometry&) const = default;
};

// Orbit around the bounding-box centre.
struct OrbitView {
  double azimuthDegrees = 0;    // about +Y; 0 looks from +Z toward -Z
  double elevationDegrees = 0;  // above the XZ plane
  double distance = 0;          // multiple of the bounding radius; 0 = frame the whole model

  bool operator==(const OrbitView&) const = default;
};

// An explicit viewpoint, in model coordinates.
struct LookAtView {
  Vec3 eye{0, 0, 3};
  Vec3 target{0, 0, 0};
  Vec3 up{0, 1, 0};

  bool operator==(const LookAtView&) const = default;
};

struct SceneCamera {
  std::variant<OrbitView, LookAtView> view = OrbitView{};
  Camera::Projection projection = Camera::Projection::Perspective;
  double fovYDegrees = 30;  // perspective: vertical field of view, in (0, 180)
  double orthoHeight = 0;   // orthographic: MODEL units the image height spans; 0 = frame the model

  bool operator==(const SceneCamera&) const = default;
};

// A region given as the vertices inside a sphere (model coordinates), so it
// survives re-meshing; or as explicit vertex indices (as a GUI selection gives it).
struct SphereRegion {
  Vec3 center{0, 0, 0};
  double radius = 0;  // model units, > 0

  bool operator==(const SphereRegion&) const = default;
};
using VertexRegion = std::vector<int>;
using LightRegion = std::variant<SphereRegion, VertexRegion>;

struct SceneLight {
  std::string name;     // shown in the GUI; "" = "light N"
  bool enabled = true;  // a disabled light keeps its settings but lights nothing
  AuxiliaryLight::Type type = AuxiliaryLight::Type::Spot;
  Vec3 position{0, 0, 0};   // model coordinates (spot, point)
  // Spot: axis (zero = toward the region's centroid); directional: the
  // direction the light travels. Unchanged by normalisation (uniform scale).
  Vec3 direction{0, 0, 0};
  double intensity = 1.0;
  // Attenuation 1 / (kc + kl δ + kq δ²) with δ in WORKING-space units, so one
  // set of constants behaves the same on models of any size.
  double kc = 1.0, kl = 0.0, kq = 0.0;
  double cutoffDegrees = 0;  // spot half-angle; 0 = just cover the region
  LightRegion region = SphereRegion{};

  bool operator==(const SceneLight&) const = default;
};

struct SceneLights {
  MainLight main = MainLight::Headlight;
  double mainIntensity = 1.0;
  std::vector<SceneLight> auxiliary;

  bool operator==(const SceneLights&) const = default;
};

struct LineTypeSettings {
  bool enabled = false;
  StrengthThreshold threshold{StrengthThreshold::Mode::Absolute, 0.0};
  double trim = 0;             // the type's own trim (lines/extract.h: hasTrim, trimMeaning)
  std::vector<double> levels;  // isophotes: the levels of f (empty: the defaults)
  // Fade each line by its strength (strengthOpacity in pipeline.h): weak
  // lines just over the threshold faint, strong ones solid.
  bool fadeByStrength = false;
  LineStyle visible;
  LineStyle hidden;
  // Contours: also the creases seen edge-on, one face toward the viewer and
  // one away (ContourParameters::onCreases, docs/feature-lines.md).
  bool onCreases = true;
  // Geometry-image PELs: the grid resolution N (0: automatic, docs/geometry-images.md).
  int resolution = 0;

  bool operator==(const LineTypeSettings&) const = default;
};

struct SceneOutput {
  int width = 1024, height = 1024;
  Background background = Background::White;
  bool hiddenLines = false;  // also draw the hidden parts (dashed layers below the visible ones)

  bool operator==(const SceneOutput&) const = default;
};

// A shaded render of the model under the lines (docs/shading.md): the PNG
// composites the lines over it, the SVG carries it as a bottom raster layer
// "shading". Lit by the scene's main light, as the PELs are.
// Shading learned from an example (docs/synthesis.md, SPEC §6): the shaded
// render B restyled as the example pair A : A′ shows, B′ drawn as the
// underlay instead of B. Off while `style` is empty.
enum class ExampleMethod { FeatureGuided, Analogy, Quilting };
std::string toString(ExampleMethod m);
ExampleMethod exampleMethodFromString(const std::string& s);  // "feature-guided", "analogy", "quilting"
// Where the feature field's features come from: the model's visible lines
// (projected exactly), Canny edges of B, or both.
enum class ExampleFeatures { LinesAndEdges, Lines, Edges };
std::string toString(ExampleFeatures f);
ExampleFeatures exampleFeaturesFromString(const std::string& s);  // "lines+edges", "lines", "edges"

struct SceneShadingExample {
  std::string style;   // A′: the example drawing (PNG, JPEG); empty: no example
  std::string source;  // A: its unfiltered version; empty: A′ smoothed (example_source.h)
  ExampleMethod method = ExampleMethod::FeatureGuided;
  ExampleFeatures features = ExampleFeatures::LinesAndEdges;
  double kappaNear = 0.5, kappaFar = 25;  // feature-guided: κ on a feature and far from every one
  double kappa = 2;                       // analogy: the global κ
  double w = 0.2, sigma = 7;              // the feature field v = exp(−(w d)² / 2σ²), d in px at 1024
  int levels = 0;                         // pyramid levels, 0: automatic
  int neighbourhood = 5;                  // the analogy's window side (odd)
  int patch = 24;                         // quilting's block side, px
  bool colour = true;                     // B′ in A′'s colours (false: its luminance)
  bool remapLuminance = false;            // A's luminance remapped to B's mean and deviation (Hertzmann §3.4)
  std::uint64_t seed = 1;                 // quilting's choices among near-best blocks
  // Feature lines the user draws, added to the field's features: polylines
  // in pixels of a 1024-pixel-wide drawing (scaled with the output width).
  std::vector<std::vector<Vec2>> featureLines;

  bool enabled() const { return !style.empty(); }
  bool operator==(const SceneShadingExample&) const = default;
};

struct SceneShading {
  bool enabled = false;
  ShadingStyle style = ShadingStyle::Lambert;
  int toonBands = 3;   // toon: 1..64
  double ambient = 0;  // Lambert and toon: 0..1
  SceneShadingExample example;  // applied to the shading when enabled and example.style is set

  bool operator==(const SceneShading&) const = default;
};

// Sketchy strokes (docs/strokes.md): the visible lines of the chosen types
// cut into perceptual strokes and drawn instead of them, one layer per level.
struct SceneStrokes {
  StrokeParameters parameters;  // parameters.enabled turns the stage on
  LineStyle style{"#1a1a1a", 1.2, 1.0, false};
  bool layerPerType = false;    // one layer per level and source type ("strokes K=90 contours")
  std::vector<int> hiddenLevels;  // indices into parameters.levels whose strokes are not drawn

  bool operator==(const SceneStrokes&) const = default;
};

// What one group of lines or strokes differs in from the style's look
// (docs/style.md, "Overrides"): the first override whose type and level match
// a stroke sets each field it gives; later matching overrides set the fields
// the earlier ones left unset.
struct StyleOverride {
  std::optional<LineType> type;  // none: every type
  std::optional<int> level;      // index into strokes.parameters.levels; none: every level and plain lines
  std::optional<Medium> medium;
  std::string color;             // "#rrggbb"; empty: the layer's colour
  std::optional<double> opacity;      // multiplies the layer's opacity, 0..1
  std::optional<double> widthFactor;  // multiplies the thickness, > 0
  std::optional<PencilGrade> grade;
  std::optional<double> pressure;     // 0..1

  bool operator==(const StyleOverride&) const = default;
};

// The sheet the media lie on (style/paper.h): a procedural kind or a tile
// image, drawn as the drawing's background when `visible`.
struct ScenePaper {
  std::string kind = "medium";  // "smooth", "medium", "rough"
  std::string image;            // a tile image (PNG); when set, it replaces `kind`
  double roughness = 1;         // of an image paper, 0..1
  bool visible = true;
  std::uint64_t seed = 1;       // of a procedural paper

  bool operator==(const ScenePaper&) const = default;
};

// Lines and strokes drawn as disk B-spline bodies in a medium (SPEC 5,
// docs/style.md): the visible lines (or the strokes stage's strokes) through
// the stroke modifiers and thickness schemes, fitted as DBSCs within
// `tolerance`, exported as filled outlines and, in a medium other than ink,
// rendered with its texture on paper. Colour and opacity come from each
// layer's own style (the line type's visible style, strokes.style).
struct SceneStyle {
  bool enabled = false;
  Medium medium = Medium::Ink;
  PencilGrade grade = PencilGrade::HB;
  double pressure = 1;  // 0..1
  ThicknessParameters thickness;
  StrokeModifiers modifiers;
  double tolerance = 0.25;  // pixels at 1024 px width: the DBSC fit and the outline's Béziers
  ScenePaper paper;
  double jitter = 0;        // pixels at 1024 px width: the pencil's d_rnd (SPEC 5.6)
  std::uint64_t seed = 1;   // of the thickness and modifiers' randomness and the media textures
  bool mediaInSvg = false;  // media layers also as raster layers in the SVG
  std::vector<StyleOverride> overrides;

  bool operator==(const SceneStyle&) const = default;
};

// Every line type's settings, indexed by LineType; as a new scene has them
// (each type's row of the line-type table, lines/extract.h).
using LineSettings = std::array<LineTypeSettings, kLineTypeCount>;
LineSettings defaultLineSettings();

// One isosurface of a volume scene (docs/volumes.md, SPEC §1.7) and the line
// types it is drawn with; the camera, lights, output and styles are the
// scene's.
struct SceneSurface {
  std::string name;    // names its layers and stats; "" = "iso <isovalue>"
  double isovalue = 0;
  int smoothing = 0;   // Taubin passes after extraction (IsosurfaceOptions)
  LineSettings lines = defaultLineSettings();

  LineTypeSettings& lineType(LineType type) { return lines[std::size_t(type)]; }
  const LineTypeSettings& lineType(LineType type) const { return lines[std::size_t(type)]; }
  std::string label() const;  // name, or "iso <isovalue>"
  bool operator==(const SceneSurface&) const = default;
};

// A volume (CT, MRI, simulation output) drawn through its isosurfaces. When
// `path` is set it stands in for the scene's mesh: each surface is extracted
// (volume/isosurface.h), normalised by the volume's bounding box (so every
// surface shares one working space and the camera frames the volume) and
// drawn through the mesh pipeline with its own line types. The surfaces do
// not hide each other's lines: each is tested against its own faces only,
// the illustrators' see-through convention (an outer skin in contours over
// the inner structure). The last surface is the focus: the scene's
// auxiliary lights, shading, strokes, style and example shading apply to
// it; the others are drawn as plain lines under the main light.
struct SceneVolume {
  std::string path;                    // as usable from the current directory (scene files store it relative)
  std::optional<RawVolumeHeader> raw;  // what a header-less .raw holds
  int step = 1;                        // IsosurfaceOptions::step, 1..16
  std::vector<SceneSurface> surfaces;  // drawn in order, later ones on top

  bool enabled() const { return !path.empty(); }
  bool operator==(const SceneVolume&) const = default;
};

struct Scene {
  SceneMesh mesh;
  SceneGeometry geometry;
  SceneCamera camera;
  SceneLights lights;
  // Settings of every line type, indexed by LineType (see lineType()).
  LineSettings lines;
  SceneOutput output;
  SceneShading shading;
  VisibilityParameters visibility;
  SceneStrokes strokes;
  SceneStyle style;
  SceneVolume volume;  // when enabled, drawn instead of the mesh

  // Starts from the artist-facing defaults (see defaultScene()).
  Scene();

  LineTypeSettings& lineType(LineType type);
  const LineTypeSettings& lineType(LineType type) const;

  bool operator==(const Scene&) const = default;
};

// The line types a scene offers, in drawing order (also the order of stats
// and SVG layers): the available ones (lines/extract.h).
inline std::span<const LineType> sceneLineTypes() { return availableLineTypes(); }

// Checks ranges the type system cannot (sizes >= 1, finite numbers, fov in
// (0,180), radii > 0, colours "#rrggbb", ...). Throws ParameterError whose
// message names the field, e.g. "output.width must be >= 1 (got 0)".
void validateScene(const Scene& scene);

}  // namespace photic
