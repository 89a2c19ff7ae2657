// Thickness schemes of the style stage (SPEC 5.5; Blender Freestyle's
// thickness modifiers are the model, docs/thickness.md compares them): a
// per-point radius along a 2D stroke polyline, later fitted as a disk B-spline
// curve (SPEC 5.1, dbsc/). The entry point that applies them, after the
// geometry modifiers, is strokeBodies (style/modifiers.h).
//
// Every length is in pixels of a drawing 1024 pixels wide and scales with the
// output width (ThicknessContext::scale = width / 1024), as in strokes/.
//
// The width (diameter) at a point is the product of the enabled schemes:
//
//     w(s) = W · Π_k f_k(s),   r(s) = max(minRadius, scale · w(s) / 2)
//
// W = constant.width (1 px with the constant scheme off, so the product of the
// other factors is then the width in px), f_k each enabled scheme's factor.
// A scheme that needs an attribute the input does not carry (an empty vector,
// or a non-finite value at that point) gives factor 1 there, not an error.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "photic/core/vec.h"
#include "photic/lines/LineSet.h"

namespace photic {

// One stroke (or visible polyline) as the style stage receives it: pixels,
// y down, and per point the attributes the schemes read. Every attribute
// vector is empty or has one value per point.
struct ThicknessInput {
  std::vector<Vec2> points;
  std::vector<double> depth;             // view distance (any unit, as the depth range)
  std::vector<double> strength;          // line strength, e.g. PEL |∇f|
  // Distance in output pixels from the point to the nearest isophote of the
  // shading (isophoteDistances + sampleGrid below), and the shading's
  // brightness in [0, 1] there (either negative or non-finite: missing there,
  // as sampleGrid gives -1 off the surface).
  std::vector<double> isophoteDistance, brightness;
  bool closed = false;                   // the last point joins the first
  LineType type = LineType::Pel;
  int level = 0;                         // segmentation level (strokes/)
  std::uint64_t id = 0;                  // keys the stroke's random draws, with the context's seed
};

// Constant: the base width W in px (at 1024). Off: W = 1 px.
struct ConstantThickness {
  bool enabled = true;
  double width = 2.5;
  bool operator==(const ConstantThickness&) const = default;
};

// Random, seeded per stroke (key: context seed, input id):
//   f = (1 + a·(2U - 1)) · (1 + b·v(s / period))
// U uniform in [0, 1) once per stroke, v smooth value noise in [-1, 1]
// (random knot values every `period` px, smoothstep between them).
struct RandomThickness {
  bool enabled = false;
  double strokeAmplitude = 0.25;  // a in [0, 1]
  double alongAmplitude = 0.15;   // b in [0, 1]
  double period = 40;             // px
  bool operator==(const RandomThickness&) const = default;
};

// Where the depth scheme's [near, far] comes from: the context (the frame's
// range, passed in by the caller) or the extremes of all inputs' depths.
enum class DepthRange { Frame, Strokes };

// Depth (nearer = thicker): t = clamp((d - near) / (far - near), 0, 1),
//   f = maxFactor + (minFactor - maxFactor) · t
// (far <= near, a flat range: f = (minFactor + maxFactor) / 2).
struct DepthThickness {
  bool enabled = false;
  double minFactor = 0.5;  // at far
  double maxFactor = 1.5;  // at near
  DepthRange range = DepthRange::Frame;
  bool operator==(const DepthThickness&) const = default;
};

// Curvature of the 2D stroke: κ the Menger curvature (circle through the
// point and its neighbours at arc distance `window`), ρ = radius (px),
//   f = 1 + (bendFactor - 1) · min(ρ κ, 1)
// so bends of radius ρ or tighter get bendFactor. Default thinner in bends:
// a disk wider than the bend's radius makes the DBSC envelope fold (the
// centre turns tighter than r, docs/dbsc.md), and inked bends narrow.
struct CurvatureThickness {
  bool enabled = false;
  double bendFactor = 0.6;  // >= 0; > 1 makes bends thicker
  double radius = 8;        // ρ, px
  bool operator==(const CurvatureThickness&) const = default;
};

// Line strength: f = clamp(strength / reference, minFactor, maxFactor);
// reference 0: the median of every input point's strength (strength units
// differ between line types), which gives factor 1 where it is 0.
struct StrengthThickness {
  bool enabled = false;
  double reference = 0;
  double minFactor = 0.5, maxFactor = 1.5;
  bool operator==(const StrengthThickness&) const = default;
};

// Isophote distance (Goodwin et al. 2007): a dark line stands for the dark
// region of the shading, so its half-width is the distance d from the line
// to that region's boundary, the isophote at `threshold`:
//   f = clamp(d / referenceDistance, minFactor, maxFactor)  where brightness < threshold
//   f = minFactor                                            where brightness >= threshold
// (no brightness: the first line). Lines thin out in bright areas.
struct IsophoteThickness {
  bool enabled = false;
  double threshold = 0.5;         // in [0, 1]; isophoteLevels(1) is {0.5}
  double referenceDistance = 4;   // px: the distance of factor 1
  double minFactor = 0.25, maxFactor = 2;
  bool operator==(const IsophoteThickness&) const = default;
};

// Taper shapes: the factor at u = (arc distance from the end) / length, u in [0, 1]:
// Linear u, Smooth 3u² - 2u³, Power u^exponent.
enum class TaperShape { Linear, Smooth, Power };

// Taper at the ends of open strokes: f = shape(min(s / startLength, 1)) ·
// shape(min((L - s) / endLength, 1)), L the stroke's arc length; when
// startLength + endLength > L both shrink in proportion to fit. Closed
// strokes have no ends (f = 1). The tip's radius is 0, then minRadius.
struct TaperThickness {
  bool enabled = true;
  double startLength = 8, endLength = 8;  // px, >= 0 (0: that end not tapered)
  TaperShape shape = TaperShape::Smooth;
  double exponent = 1;  // Power only, > 0
  bool operator==(const TaperThickness&) const = default;
};

// Along stroke: f is the piecewise-linear curve through (t_i, factor_i) at
// t = s / L, the normalised arc length (constant beyond the first/last t).
struct CurvePoint {
  double t = 0, factor = 1;
  bool operator==(const CurvePoint&) const = default;
};
struct AlongStrokeThickness {
  bool enabled = false;
  std::vector<CurvePoint> curve{{0, 1}, {1, 0.5}};  // >= 2 points, t in [0, 1] strictly increasing
  bool operator==(const AlongStrokeThickness&) const = default;
};

// Calligraphy (a broad nib held at penAngle): φ the tangent's angle,
//   f = minFactor + (maxFactor - minFactor) · |sin(φ - penAngle)|
// Angles in degrees counter-clockwise on screen from +x (with y down,
// φ = atan2(-dy, dx)): strokes along the nib's edge are thinnest.
struct CalligraphyThickness {
  bool enabled = false;
  double penAngle = 45;
  double minFactor = 0.5, maxFactor = 1.5;
  bool operator==(const CalligraphyThickness&) const = default;
};

// Noise (Freestyle's thickness noise): the width varies by ±amplitude px,
//   f = 1 + (amplitude / W) · n(s / period)
// n smooth gradient (Perlin) noise in [-1, 1], seeded per stroke.
struct NoiseThickness {
  bool enabled = false;
  double amplitude = 0.75;  // px of width, >= 0
  double period = 20;       // px
  bool operator==(const NoiseThickness&) const = default;
};

struct ThicknessParameters {
  ConstantThickness constant;
  RandomThickness random;
  DepthThickness depth;
  CurvatureThickness curvature;
  StrengthThickness strength;
  IsophoteThickness isophote;
  TaperThickness taper;
  AlongStrokeThickness alongStroke;
  CalligraphyThickness calligraphy;
  NoiseThickness noise;
  // Arc distance (px) to the neighbours that tangents and curvature are
  // measured with, so pixel steps do not show as bends.
  double window = 3;
  // The least radius (px), so a body never pinches to a point mid-stroke;
  // 0 allows exact zeros (taper tips). radius >= 0 is all the DBSC fit needs.
  double minRadius = 0.05;

  bool operator==(const ThicknessParameters&) const = default;
};

// What the schemes need from the frame.
struct ThicknessContext {
  double scale = 1;                  // output width / 1024
  double nearDepth = 0, farDepth = 1;  // the frame's depth range (DepthRange::Frame)
  std::uint64_t seed = 1;
};

// The names the scene file and photic-render use: "constant", "random",
// "depth", "curvature", "strength", "isophote", "taper", "along-stroke",
// "calligraphy", "noise"; taper shapes "linear", "smooth", "power"; depth
// ranges "frame", "strokes". The parsers throw ParameterError listing the
// accepted names.
enum class ThicknessScheme { Constant, Random, Depth, Curvature, Strength, Isophote, Taper, AlongStroke, Calligraphy, Noise };
std::string toString(ThicknessScheme scheme);
std::string toString(TaperShape shape);
std::string toString(DepthRange range);
ThicknessScheme thicknessSchemeFromString(const std::string& s);
TaperShape taperShapeFromString(const std::string& s);
DepthRange depthRangeFromString(const std::string& s);

// Every scheme, in the order above; a scheme's enabled flag by name.
const std::vector<ThicknessScheme>& allThicknessSchemes();
bool isEnabled(const ThicknessParameters& params, ThicknessScheme scheme);
void setEnabled(ThicknessParameters& params, ThicknessScheme scheme, bool enabled);

// Checks every field (enabled or not); throws ParameterError naming it, e.g.
// "thickness: taper.startLength must be finite and >= 0 (got -1)".
void validateThicknessParameters(const ThicknessParameters& params);
// scale finite and > 0; the frame's depth range finite.
void validateThicknessContext(const ThicknessContext& context);

// The isophote levels for `count` levels: k / (count + 1), k = 1..count.
std::vector<double> isophoteLevels(int count);

// Distance field to the isophotes of a brightness grid (row-major, width ×
// height, pixel (x, y) centred at (x + 0.5, y + 0.5), values in [0, 1];
// negative: no surface, e.g. background). Isophotes are the level sets at
// isophoteLevels(levels), traced by marching squares between pixel centres
// (linear interpolation, saddles split by the cell's mean) into sub-pixel
// segments; no isophote runs through a cell with a negative corner. Each
// pixel gets the Euclidean distance (grid px) from its centre to the nearest
// segment, found by a two-pass raster propagation of nearest segments over 8
// neighbours (8SSEDT's shape, with exact point-to-segment distances), then
// each pixel's segment walked along its isophote to the piece nearest the
// pixel: exact where isophotes are straight. With no isophote at all: the
// grid's diagonal.
// Throws ParameterError for a size mismatch, width or height < 1, levels
// outside 1..255, or a non-finite value.
std::vector<float> isophoteDistances(const std::vector<float>& brightness, int width, int height, int levels);

// Bilinear lookup of a width × height grid (centres as above, clamped at the
// border) at each point; corners with a negative value are left out and the
// other weights renormalised (all negative, or a non-finite point: -1).
std::vector<double> sampleGrid(const std::vector<float>& grid, int width, int height, const std::vector<Vec2>& points);

}  // namespace photic
