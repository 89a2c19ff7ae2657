// The sampling behind outline(), shared with the Bézier outline and the
// triangulation (SPEC §5.2, §5.3): adaptive envelope samples on the curve's
// polynomial pieces, cap arcs and cap shapes.
#pragma once
#include <vector>

#include "photic/core/vec.h"
#include "photic/dbsc/bspline.h"
#include "photic/dbsc/envelope.h"
#include "pieces.h"

namespace photic::dbsc_detail {

constexpr double kPi = 3.14159265358979323846;

struct Sample {
  double t = 0;
  DiskPoint disk;
  EnvelopePoint envelope;
};

Sample sampleAt(const Pieces& pieces, int piece, double t);

// SPEC §5.3's interior point from an evaluated disk and its envelope (the
// centre where the envelope is not valid); u clamped to [-1, 1].
Vec2 interiorPoint(const DiskPoint& disk, const EnvelopePoint& envelope, double u);

// validate() and a positive finite tolerance, else ParameterError naming `what`.
void checkTolerance(const char* what, const DiskBSpline& curve, double tolerance);

// Parameters from a to b: 8 per knot span, halved until the envelope's chord
// error is within the tolerance on both sides and where validity changes
// (depth at most 14). Includes both ends (for a closed curve b is the seam
// again, its sample the same point as a's).
std::vector<Sample> sampleEnvelope(const Pieces& pieces, double tolerance);

// The sample with the largest radius (the region when no envelope exists).
const Sample& largestDisk(const std::vector<Sample>& samples);

// The arc of a circle centred at c from `from` to `to` going the way round
// that passes direction `through`: the unit vector from c towards `from`,
// and the signed sweep in radians.
struct ArcSweep {
  Vec2 direction;
  double sweep = 0;
};
ArcSweep arcSweep(Vec2 c, Vec2 from, Vec2 to, Vec2 through);

// Points strictly between `from` and `to` on <c; r> along arcSweep, steps
// with sagitta at most the tolerance (and at most 90°).
void appendArc(Vec2 c, double r, Vec2 from, Vec2 to, Vec2 through, double tolerance, std::vector<Vec2>& out);

// The two corners of a square cap at an end sample: the envelope points
// `from` then `to` (left then right at the end, right then left at the
// start) pushed out by r along `outward` (c' at the end, -c' at the start,
// normalised here).
struct SquareCorners {
  Vec2 first, second;
};
SquareCorners squareCorners(const Sample& end, Vec2 from, Vec2 to, Vec2 outward);

}  // namespace photic::dbsc_detail
