// Export and rendering forms of a disk B-spline curve's region (SPEC §5.2,
// §5.3): the boundary as a closed path of cubic Béziers (for SVG/PDF), and a
// triangulation of the interior carrying (t, u) at every vertex.
// Coordinates are the drawing's (pixels, y down), as in envelope.h.
#pragma once
#include <vector>

#include "photic/core/vec.h"
#include "photic/dbsc/bspline.h"

namespace photic {

// How an open DBSC ends (Freestyle's caps): Round, the half disks of the end
// circles (the default, SPEC 5.2); Butt, straight across between the two end
// envelope points; Square, the butt moved outward by the end radius along
// the end tangent. Closed DBSCs have no ends.
enum class CapStyle { Round, Butt, Square };

struct CubicBezier {
  Vec2 p0, p1, p2, p3;
};

// The region's boundary in outline()'s order (left envelope start → end, end
// cap, right envelope back, start cap) as a closed path: consecutive segments
// share endpoints exactly and the last p3 equals the first p0.
// Envelope pieces: cubic Hermite segments of the envelope between parameters
// t0 < t1 with its exact tangents (the derivative of the §5.2 formula, from
// c, c', c'', r, r', r''), split at knots and halved until the Bézier at the
// fractions k/8 (k = 1..7) lies within `tolerance` of the envelope point at
// the same fraction of [t0, t1] (a bound on the distance to the envelope).
// Caps: arcs of the end disks (the same arcs as outline()), in pieces of at
// most 90° by the 4/3·tan(θ/4) construction, more pieces while the
// construction's radial error (≈ 2.7e-4 r at 90°, as θ⁶) exceeds the
// tolerance. Parameters with no envelope point (s <= F²) are found by
// outline()'s sampling; across such a gap the path goes straight (a
// degenerate cubic, control points at thirds of the chord). Unlike outline(),
// envelope pieces inside other disks of the curve (radius changing faster
// than the centre moves near a gap, centre turning tighter than r) are kept,
// so there the path is the envelope, not the union's boundary. With no
// envelope point at all, the circle of the largest disk. Deterministic.
// Throws ParameterError for an invalid curve or a tolerance not > 0 and finite.
std::vector<CubicBezier> outlineBeziers(const DiskBSpline& curve, double tolerance);

// A triangulation of the region (SPEC §5.3).
// Strip: one row of 5 vertices, u = -1, -0.5, 0, 0.5, 1 (right envelope,
// centre, left envelope; interiorPoint(t, u) exactly), at each parameter of
// outline()'s sampling (envelope chord error <= tolerance) that has an
// envelope point; rows without one are left out and the rows either side of
// such a gap are joined directly. Caps: fans from the centre vertex of the
// first/last row round the cap arc (sagitta <= tolerance). Cap vertices carry
// t of that row (a or b where the ends have an envelope point) and u along
// the arc, linear in angle: at the end cap from +1 (left envelope point) to
// -1 (right), at the start cap from -1 (right) to +1 (left); their positions
// are on the end circle, not interiorPoint(t, u). The arc ends are the rows'
// u = ±1 vertices (shared). With no envelope point at all: a fan over the
// circle of the largest disk from c + (r, 0) round,
// u from -1 to 1 linear in angle (the seam vertex carries -1), centre u = 0.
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
StrokeMesh triangulate(const DiskBSpline& curve, double tolerance);

}  // namespace photic
