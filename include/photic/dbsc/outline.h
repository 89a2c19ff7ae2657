// Export and rendering forms of a disk B-spline curve's region (SPEC §5.2,
// §5.3): the boundary as a closed path of cubic Béziers (for SVG/PDF), and a
// triangulation of the interior carrying (t, u) at every vertex.
// Coordinates are the drawing's (pixels, y down), as in envelope.h.
#pragma once
#include <vector>

#include "photic/core/vec.h"
#include "photic/dbsc/bspline.h"
#include "photic/dbsc/envelope.h"

namespace photic {

struct CubicBezier {
  Vec2 p0, p1, p2, p3;
};

// A closed path of cubic Béziers: consecutive segments share endpoints
// exactly and the last p3 equals the first p0.
using BezierContour = std::vector<CubicBezier>;

// The region's boundary as closed contours, in outlinePolygons()'s order
// (envelope.h). Open curve: one contour, left envelope start → end, end cap,
// right envelope back, start cap. Caps (CapStyle, envelope.h): Round, arcs
// of the end disks in pieces of at most 90° by the 4/3·tan(θ/4)
// construction, more pieces while the bound r·(2/27)·(θ/4)⁶/cos²(π/8) of its
// radial error r·(2/27)·sin⁶(θ/4)/cos²(θ/4) exceeds the tolerance; Butt, one straight segment from the left
// to the right envelope point; Square, three straight segments, out by r
// along the end tangent ±c'/|c'|, across, and back. Closed curve: two
// contours, the left envelope loop from a round to b and the right loop
// traversed backwards (opposite orientations: nonzero and even-odd fill
// both give the ring); the cap style is ignored.
// Envelope pieces: cubic Hermite segments of the envelope between parameters
// t0 < t1 with its exact tangents (the derivative of the §5.2 formula, from
// c, c', c'', r, r', r''), split at knots and halved (at most 16 times, then
// a straight segment) until the Bézier at the fractions k/8 (k = 1..7) lies
// within `tolerance` of the envelope point at the same fraction of [t0, t1]
// (a bound on the distance to the envelope); one evaluation of the curve
// serves both sides. Gaps (parameters with s <= F², no envelope point) are
// looked for only on knot spans where the Bernstein coefficients of
// |c'|² - r'² are not all positive: there a grid of 8 intervals, halved 14
// times where validity changes, finds the runs with an envelope point;
// across a gap each side goes straight (a degenerate cubic, control points at
// thirds of the chord). Unlike outline(), envelope pieces inside other disks
// of the curve (radius changing faster than the centre moves near a gap,
// centre turning tighter than r) are kept, so there the path is the envelope,
// not the union's boundary. With no envelope point at all, one contour: the
// circle of the largest sampled disk. Deterministic.
// Throws ParameterError for an invalid curve or a tolerance not > 0 and finite.
std::vector<BezierContour> outlineContours(const DiskBSpline& curve, double tolerance, CapStyle cap = CapStyle::Round);

// outlineContours() of every curve, the curves spread over threads
// (src/core/parallel.h); out[i] is outlineContours(curves[i], ...) exactly,
// whatever the thread count. Throws what outlineContours throws for the
// invalid curve of lowest index (every curve is tried first).
std::vector<std::vector<BezierContour>> outlineContours(const std::vector<DiskBSpline>& curves, double tolerance,
                                                       CapStyle cap = CapStyle::Round);

// The contours as one closed path: an open curve's one contour; a closed
// curve's two joined at their first points by a straight bridge there and
// back (the bridge's two segments cancel in filling), like outline().
BezierContour outlineBeziers(const DiskBSpline& curve, double tolerance, CapStyle cap = CapStyle::Round);

// A triangulation of the region (SPEC §5.3).
// Strip: one row of 5 vertices, u = -1, -0.5, 0, 0.5, 1 (right envelope,
// centre, left envelope; interiorPoint(t, u) exactly), at each parameter of
// outline()'s sampling (envelope chord error <= tolerance) that has an
// envelope point; rows without one are left out and the rows either side of
// such a gap are joined directly.
// Caps of an open curve (the vertices after the first stripVertices):
// Round, fans from the centre vertex of the first/last row round the cap arc
// (sagitta <= tolerance); the cap vertices carry t of that row (a or b where
// the ends have an envelope point) and u along the arc, linear in angle: at
// the end cap from +1 (left envelope point) to -1 (right), at the start cap
// from -1 (right) to +1 (left); their positions are on the end circle, not
// interiorPoint(t, u); the arc ends are the rows' u = ±1 vertices (shared).
// Butt: no cap vertices, the strip ends at the end rows (which bend at the
// centre where r' != 0 there, so they meet the outline's straight butt line
// only where r' = 0). Square: the end row pushed out by r along ±c'/|c'|, 5
// vertices with the row's t and u (positions interiorPoint(t, u) + r·(±c'/|c'|)),
// and a quad (two triangles) between each pair of neighbours.
// Closed curve: a closed strip, no caps: the seam row appears twice, at t = a
// (the first row) and at t = b (the last row, the same positions), so t
// runs continuously round the loop and jumps only there; where the seam has
// no envelope point, the last row with one is joined to the first.
// With no envelope point at all: a fan over the circle of the largest disk
// from c + (r, 0) round, u from -1 to 1 linear in angle (the seam vertex
// carries -1), centre u = 0.
// Orientation: every triangle (i, j, k) has (p_j - p_i) × (p_k - p_i) > 0 in
// (x, y) for a curve whose left side (envelope.h) is the outline's first
// side, i.e. the same turning sense as outline(): counter-clockwise with y
// up, clockwise as seen on a y-down screen. triangles holds index triples.
struct StrokeMesh {
  std::vector<Vec2> positions;
  std::vector<Vec2> tu;  // (t, u) per vertex
  std::vector<int> triangles;
  int stripVertices = 0;  // the first stripVertices vertices are the strip's
};
StrokeMesh triangulate(const DiskBSpline& curve, double tolerance, CapStyle cap = CapStyle::Round);

}  // namespace photic
