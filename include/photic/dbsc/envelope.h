// The boundary and interior of a disk B-spline curve's region (SPEC §5.2,
// §5.3): the envelope of the circles |x - c(t)| = r(t), round end caps, the
// (t, u) parameterisation of the interior, and a sampled outline polygon.
#pragma once
#include <vector>

#include "photic/core/vec.h"
#include "photic/dbsc/bspline.h"

namespace photic {

// The two envelope points at one parameter. With X = x - c_x, Y = y - c_y,
// C = r, D = c_x', E = c_y', F = r', s = D² + E² (SPEC §5.2, sign of the Y
// term corrected from the dissertation):
//   X = (-C D F ± C E sqrt(s - F²)) / s,  Y = (-C E F ∓ C D sqrt(s - F²)) / s.
// `left` is the upper sign ("+" in X, "-" in Y): the offset leans along
// (E, -D), the tangent turned by -90°, which is the left of the direction of
// travel in the drawing's y-down coordinates (the right in y-up ones).
// Both satisfy |x - c| = r and (x - c)·c' = -r r'.
// valid is false where s <= F² (also where c' = 0): the radius changes at
// least as fast as the centre moves, so the circle of t lies in the union of
// its neighbours and contributes no envelope point; left and right are then
// the centre c(t), finite, so no caller meets a NaN.
struct EnvelopePoint {
  Vec2 left, right;
  bool valid = false;
};

// The formula alone, from centre, radius and their first derivatives.
EnvelopePoint envelopeAt(const DiskPoint& point);
EnvelopePoint envelopeAt(const DiskBSpline& curve, double t);

// SPEC §5.3: the point at fraction |u| of the way from c(t) to the envelope
// point on the side of sign(u) (u > 0: left, u < 0: right), u clamped to
// [-1, 1]. Where the envelope is not valid it is c(t).
Vec2 interiorPoint(const DiskBSpline& curve, double t, double u);

// How an open DBSC ends (Freestyle's caps): Round, the half disks of the end
// circles (the default, SPEC 5.2); Butt, straight across between the two end
// envelope points; Square, the butt moved outward by the end radius along
// the end tangent (so a straight tube of length L and radius r covers
// 2r(L + 2r)). Closed DBSCs have no ends and ignore it.
enum class CapStyle { Round, Butt, Square };

// Closed polygons (first vertex not repeated) bounding the region.
// Open curve: one polygon, the left envelope from start to end, the end cap,
// the right envelope back, the start cap. Round caps are arcs of the end
// disks between the two envelope points, on the outside (through
// c ± r·c'/|c'|), in steps whose sagitta is at most `tolerance`; Butt caps
// add no vertex (the polygon's edge joins the two envelope points); Square
// caps add the two envelope points pushed out by r along ±c'/|c'|.
// Closed curve: two polygons, the left envelope loop from a round to b and
// the right one traversed backwards, so their orientations are opposite and
// nonzero and even-odd filling both give the ring (SPEC §5.1: genus 1).
// Parameter intervals are halved until the envelope point at the midpoint
// lies within `tolerance` of the chord on both sides (depth at most 14 below
// a first grid of 8 intervals per knot span). Parameters with no envelope
// point are skipped; where the ends have none, the caps are taken at the
// nearest parameter that has one; with none at all, the outline is the
// circle of the largest disk (one polygon, open or closed). Envelope
// vertices strictly inside another sampled disk of the curve (where the
// radius changes faster than the centre moves, or the centre curve turns
// tighter than r) are not on the region's boundary and are dropped, their
// neighbours joined by a chord. This assumes a centre curve without
// self-intersection. Deterministic for a given curve and tolerance.
std::vector<std::vector<Vec2>> outlinePolygons(const DiskBSpline& curve, double tolerance,
                                               CapStyle cap = CapStyle::Round);

// The same boundary as one polygon: for an open curve outlinePolygons()'s
// one; for a closed curve its two loops joined into a keyhole, the left loop
// from its first vertex round and back to it, an edge to the right loop's
// first vertex, the right loop, and the (implicit) closing edge back: the two
// bridge edges coincide and cancel, so the polygon fills as the ring.
std::vector<Vec2> outline(const DiskBSpline& curve, double tolerance, CapStyle cap = CapStyle::Round);

}  // namespace photic
