// Stroke modifiers of the style stage (Freestyle's geometry modifiers that
// suit a disk body, its dashed line and caps; docs/thickness.md) and the one
// entry point from strokes to stroke bodies: polylines with a radius per
// point, which the DBSC fit (dbsc/) turns into disk B-spline curves.
//
// Order per input (fixed, so a scene reads the same everywhere):
//   drop non-finite points and repeated consecutive points
//   → tip remover → backbone stretcher → smoothing → subdivision to `spacing`
//   → noise displacement → thickness (style/thickness.h) → dashes → caps.
// Lengths in px at 1024 px of output width, scaled by ThicknessContext::scale.
#pragma once
#include <string>
#include <vector>

#include "photic/core/vec.h"
#include "photic/dbsc/outline.h"
#include "photic/lines/LineSet.h"
#include "photic/style/thickness.h"

namespace photic {

// Laplacian smoothing, `iterations` Jacobi steps of
//   p_i ← p_i + strength · ((p_{i-1} + p_{i+1}) / 2 - p_i)
// with the ends of open strokes fixed (closed: every point moves).
// strength in (0, 1]: every step shrinks the second differences' sum of squares.
struct SmoothModifier {
  bool enabled = false;
  int iterations = 4;  // 0..1000
  double strength = 0.5;
  bool operator==(const SmoothModifier&) const = default;
};

// Noise displacement along the normal: p(s) + amplitude · n(s / period) · N(s),
// n smooth gradient noise in [-1, 1] seeded per stroke, so no point moves
// farther than amplitude; periodic round a closed stroke.
struct DisplaceModifier {
  bool enabled = false;
  double amplitude = 1;  // px, >= 0
  double period = 30;    // px, > 0
  bool operator==(const DisplaceModifier&) const = default;
};

// Backbone stretcher: each end of an open stroke moves out by `length` along
// its tangent (the chord to the point `window` px inward), a straight
// extension.
struct StretchModifier {
  bool enabled = false;
  double length = 4;  // px, >= 0
  bool operator==(const StretchModifier&) const = default;
};

// Tip remover: `length` is cut from both ends of an open stroke; a stroke
// not longer than 2 · length is dropped.
struct TipRemoveModifier {
  bool enabled = false;
  double length = 4;  // px, >= 0
  bool operator==(const TipRemoveModifier&) const = default;
};

// Dashed line: up to three (dash, gap) pairs repeated along the arc length
// from the stroke's start, applied after the thickness so each dash keeps the
// radii it had (each dash a body of its own, open, with the stroke's cap).
// A closed stroke is dashed round the loop: a dash running over the start
// point joins the loop's first dash.
struct DashGap {
  double dash = 8, gap = 4;  // px, both >= 0.1
  bool operator==(const DashGap&) const = default;
};
struct DashModifier {
  bool enabled = false;
  std::vector<DashGap> pattern{{8, 4}};  // 1..3 pairs
  bool operator==(const DashModifier&) const = default;
};

struct StrokeModifiers {
  TipRemoveModifier tipRemove;
  StretchModifier stretch;
  SmoothModifier smooth;
  // Segments longer than this (px) are split evenly (the input's vertices
  // kept), so the radii and the displacement have points to live on. >= 0.1.
  double spacing = 2;
  DisplaceModifier displace;
  DashModifier dash;
  CapStyle cap = CapStyle::Round;  // every open body's ends

  bool operator==(const StrokeModifiers&) const = default;
};

// A stroke body: the centre polyline and the radius at each point (finite,
// >= 0), the input to the DBSC fit. source: the index of the input it came
// from (dashes: several bodies per input).
struct StrokeBody {
  std::vector<Vec2> points;
  std::vector<double> radii;
  bool closed = false;
  CapStyle cap = CapStyle::Round;
  int source = -1;
  LineType type = LineType::Pel;
  int level = 0;
};

// Names for the scene file and photic-render: "smooth", "displace",
// "stretch", "tip-remove", "dash"; caps "round", "butt", "square". The
// parsers throw ParameterError listing the accepted names.
enum class StrokeModifierKind { Smooth, Displace, Stretch, TipRemove, Dash };
std::string toString(StrokeModifierKind kind);
std::string toString(CapStyle cap);
StrokeModifierKind strokeModifierFromString(const std::string& s);
CapStyle capStyleFromString(const std::string& s);

const std::vector<StrokeModifierKind>& allStrokeModifiers();
bool isEnabled(const StrokeModifiers& modifiers, StrokeModifierKind kind);
void setEnabled(StrokeModifiers& modifiers, StrokeModifierKind kind, bool enabled);

// Checks every field (enabled or not); throws ParameterError naming it, e.g.
// "modifiers: dash.pattern[1].gap must be finite and >= 0.1 (got 0)".
void validateStrokeModifiers(const StrokeModifiers& modifiers);

// The stage: every input through the modifiers and the thickness schemes.
// Inputs with fewer than two distinct finite points after the geometry
// modifiers give no body (a DBSC needs a centre curve), nor do dashes
// shorter than 1e-6 px. Bodies come in input order (dashes along each
// input). Deterministic for a fixed context seed, independent of the thread
// count (each input's random draws are keyed by seed and id alone). Throws
// ParameterError for bad parameters, context, or an attribute vector whose
// size is neither 0 nor the input's point count.
std::vector<StrokeBody> strokeBodies(const std::vector<ThicknessInput>& inputs, const ThicknessParameters& params,
                                     const StrokeModifiers& modifiers, const ThicknessContext& context);

}  // namespace photic
