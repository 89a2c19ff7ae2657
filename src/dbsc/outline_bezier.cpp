// The region's boundary as cubic Béziers (SPEC §5.2): Hermite segments of the
// envelope with its exact tangents, Bézier arcs or straight segments for the
// caps, one contour for an open curve and two for a closed one. Evaluation
// runs on the curve's power-basis pieces (pieces.h), one evaluation serving
// both envelope sides; gaps are searched for only where the no-gap test on
// the span's Bernstein coefficients fails.
#include <algorithm>
#include <cmath>
#include <exception>
#include <mutex>
#include <utility>

#include "../core/parallel.h"
#include "envelope_samples.h"
#include "photic/dbsc/envelope.h"
#include "photic/dbsc/outline.h"
#include "pieces.h"

namespace photic {

namespace {

using dbsc_detail::kPi;
using dbsc_detail::Pieces;

constexpr int kMaxDepth = 16;       // halvings of a knot span's piece
constexpr int kGrid = 8;            // validity grid per span that may have a gap
constexpr int kValidityDepth = 14;  // halvings locating where validity changes

// Both envelope sides at t: side 0 is the left, side 1 the right, with
// q = sqrt(s - F²) and k = C/s of the §5.2 formula x = c + k(-F c' ± q n),
// n = (E, -D), s = |c'|². Their t-derivatives dx are added by addTangents
// where a Hermite segment ends (the check points need positions only).
struct Frame {
  double t = 0;
  DiskPoint disk;
  bool valid = false, tangents = false;
  double q = 0, k = 0;
  Vec2 x[2], dx[2];
};

Frame frameAt(const Pieces& pieces, int piece, double t) {
  Frame f;
  f.t = t;
  f.disk = pieces.at(piece, t);
  const DiskPoint& p = f.disk;
  const double C = p.radius, F = p.dradius;
  const Vec2 d = p.dcentre;
  const double s = dot(d, d), disc = s - F * F;
  f.x[0] = f.x[1] = p.centre;
  if (!(s > 0) || !(disc > 0)) return f;
  f.valid = true;
  f.q = std::sqrt(disc);
  f.k = C / s;
  const Vec2 base = p.centre + (-f.k * F) * d, across = (f.k * f.q) * Vec2{d.y, -d.x};
  f.x[0] = base + across;
  f.x[1] = base - 1.0 * across;
  return f;
}

// d/dt of c + k(-F c' ± q n): c' + k' v + k v' with v = -F c' ± q n,
// k' = (F - k s')/s, q' = (s'/2 - F F')/q, s' = 2 c'·c'', F' = r''.
void addTangents(Frame& f) {
  if (f.tangents || !f.valid) return;
  const DiskPoint& p = f.disk;
  const double F = p.dradius, dF = p.ddradius, q = f.q, k = f.k;
  const Vec2 d = p.dcentre, dd = p.ddcentre;
  const double s = dot(d, d), ds = 2 * dot(d, dd);
  const double dq = (0.5 * ds - F * dF) / q, dk = (F - k * ds) / s;
  const Vec2 n{d.y, -d.x}, dn{dd.y, -dd.x};
  const Vec2 base = (-F) * d, dbase = (-dF) * d + (-F) * dd;
  for (int side = 0; side < 2; ++side) {
    const double sign = side == 0 ? 1.0 : -1.0;
    const Vec2 v = base + (sign * q) * n, dv = dbase + sign * (dq * n + q * dn);
    f.dx[side] = d + dk * v + k * dv;
  }
  f.tangents = true;
}

// Bernstein weights of the cubic at the check fractions k/8.
struct CheckWeights {
  double w[9][4];
  CheckWeights() {
    for (int k = 0; k <= 8; ++k) {
      const double f = k / 8.0, g = 1 - f;
      w[k][0] = g * g * g, w[k][1] = 3 * g * g * f, w[k][2] = 3 * g * f * f, w[k][3] = f * f * f;
    }
  }
};
const CheckWeights kChecks;

CubicBezier straightSegment(Vec2 a, Vec2 b) { return {a, a + (1.0 / 3) * (b - a), a + (2.0 / 3) * (b - a), b}; }

// Hermite segments on [f[0].t, f[8].t] for the sides in `mask` (bit 0 left,
// bit 1 right); f holds the frames at the fractions k/8. A side whose Bézier
// is within the tolerance of f[1..7] is done; the others are halved, each
// half inheriting five of the frames (its even fractions) and evaluating
// four. At the depth limit, or where the midpoint has no envelope point, a
// straight segment.
void fitSides(const Pieces& pieces, int piece, Frame* f, unsigned mask, double tolerance, int depth,
              std::vector<CubicBezier>* out) {
  const double h = f[8].t - f[0].t;
  addTangents(f[0]);
  addTangents(f[8]);
  unsigned remaining = 0;
  for (int side = 0; side < 2; ++side) {
    if (!(mask & (1u << side))) continue;
    const Vec2 a = f[0].x[side], b = f[8].x[side];
    const CubicBezier z{a, a + (h / 3) * f[0].dx[side], b - (h / 3) * f[8].dx[side], b};
    bool fits = true;
    const double tolerance2 = tolerance * tolerance;
    for (int k = 1; k < 8 && fits; ++k) {
      const double* w = kChecks.w[k];
      const Vec2 e = w[0] * z.p0 + w[1] * z.p1 + w[2] * z.p2 + w[3] * z.p3 - f[k].x[side];
      fits = f[k].valid && dot(e, e) <= tolerance2;
    }
    if (fits) out[side].push_back(z);
    else remaining |= 1u << side;
  }
  if (!remaining) return;
  if (depth >= kMaxDepth || !f[4].valid) {
    for (int side = 0; side < 2; ++side)
      if (remaining & (1u << side)) out[side].push_back(straightSegment(f[0].x[side], f[8].x[side]));
    return;
  }
  for (int half = 0; half < 2; ++half) {
    Frame child[9];
    for (int j = 0; j <= 4; ++j) child[2 * j] = f[4 * half + j];
    for (int j = 0; j < 4; ++j)
      child[2 * j + 1] = frameAt(pieces, piece, f[0].t + h * (8.0 * half + 2 * j + 1) / 16);
    fitSides(pieces, piece, child, remaining, tolerance, depth + 1, out);
  }
}

// A stretch of one piece where every sampled parameter has an envelope point
// (t0 == t1: a single such parameter).
struct Interval {
  int piece = 0;
  double t0 = 0, t1 = 0;
};

// The largest disk sampled (the region where no envelope point exists).
struct Largest {
  double radius = -1;
  Vec2 centre;
};

// The intervals of piece i with an envelope point, from the grid with the
// changes of validity located by halving.
void sampledIntervals(const Pieces& pieces, int i, std::vector<Interval>& out, Largest& largest) {
  const double t0 = pieces.start[std::size_t(i)], t1 = pieces.start[std::size_t(i) + 1];
  auto validAt = [&](double t) {
    const DiskPoint p = pieces.at(i, t);
    if (p.radius > largest.radius) largest = {p.radius, p.centre};
    return envelopeAt(p).valid;
  };
  bool previous = validAt(t0), inRun = previous;
  double previousT = t0, runStart = t0;
  for (int g = 1; g <= kGrid; ++g) {
    const double t = g == kGrid ? t1 : t0 + (t1 - t0) * g / kGrid;
    const bool now = validAt(t);
    if (now != previous) {
      double lo = previousT, hi = t;  // validity `previous` at lo, `now` at hi
      for (int depth = 0; depth < kValidityDepth; ++depth) {
        const double mid = 0.5 * (lo + hi);
        (validAt(mid) == previous ? lo : hi) = mid;
      }
      if (previous) out.push_back({i, runStart, lo});  // a run ends at its last valid parameter
      else runStart = hi;
      inRun = now;
    }
    previous = now;
    previousT = t;
  }
  if (inRun) out.push_back({i, runStart, t1});
}

// Intervals with an envelope point in parameter order, grouped into runs
// that join at knots (one interval ending where the next starts): run r is
// intervals[runStarts[r] .. runStarts[r + 1]).
struct Runs {
  std::vector<Interval> intervals;
  std::vector<std::size_t> runStarts;
  std::size_t count() const { return runStarts.size() - 1; }
  const Interval& head(std::size_t r) const { return intervals[runStarts[r]]; }
  const Interval& tail(std::size_t r) const { return intervals[runStarts[r + 1] - 1]; }
};

void validRuns(const Pieces& pieces, Largest& largest, Runs& out) {
  out.intervals.clear();
  out.runStarts.clear();
  for (int i = 0; i < pieces.count(); ++i) {
    if (dbsc_detail::noGap(pieces, i)) {
      out.intervals.push_back({i, pieces.start[std::size_t(i)], pieces.start[std::size_t(i) + 1]});
    } else {
      sampledIntervals(pieces, i, out.intervals, largest);
    }
  }
  for (std::size_t k = 0; k < out.intervals.size(); ++k) {
    const bool joins = k > 0 && out.intervals[k - 1].t1 == out.intervals[k].t0 &&
                       out.intervals[k - 1].piece + 1 == out.intervals[k].piece;
    if (!joins) out.runStarts.push_back(k);
  }
  out.runStarts.push_back(out.intervals.size());
}

// Storage reused from curve to curve on one thread (the batch outlines
// thousands of strokes; results do not depend on it).
struct Workspace {
  Pieces pieces;
  Runs runs;
  std::vector<CubicBezier> sides[2];
};

// Arc of <c; r> as outline() takes it, in n pieces of θ = sweep / n, at most
// 90°, whose radial error r (2/27) sin⁶(θ/4) / cos²(θ/4) (Goldapp 1991) is
// bounded by r (2/27) (θ/4)⁶ / cos²(π/8) <= tolerance (sin x <= x, and
// θ/4 <= π/8). The piece ends come from rotating the start direction by θ;
// cos θ, sin θ and the handle length 4/3·tan(θ/4) all from one sine and
// cosine of θ/2.
void appendArcBeziers(Vec2 c, double r, Vec2 from, Vec2 to, Vec2 through, double tolerance,
                      std::vector<CubicBezier>& out) {
  if (!(r > 0)) return;
  const dbsc_detail::ArcSweep arc = dbsc_detail::arcSweep(c, from, to, through);
  const double cos2PiOver8 = 0.5 + 0.25 * std::sqrt(2.0);
  auto bound = [&](double theta) {
    const double x = theta / 4, x2 = x * x;
    return r * (2.0 / 27) * x2 * x2 * x2 / cos2PiOver8;
  };
  int n = std::max(1, int(std::ceil(std::abs(arc.sweep) / (kPi / 2))));
  while (bound(std::abs(arc.sweep) / n) > tolerance) ++n;
  const double half = arc.sweep / n / 2, ch = std::cos(half), sh = std::sin(half);
  const double cosine = ch * ch - sh * sh, sine = 2 * sh * ch, k = (4.0 / 3) * (sh / (1 + ch)) * r;
  Vec2 v = arc.direction, p0 = from;
  for (int i = 0; i < n; ++i) {
    const Vec2 next{cosine * v.x - sine * v.y, sine * v.x + cosine * v.y};
    const Vec2 p3 = i == n - 1 ? to : c + r * next;
    out.push_back({p0, p0 + k * Vec2{-v.y, v.x}, p3 - k * Vec2{-next.y, next.x}, p3});
    v = next;
    p0 = p3;
  }
}

void appendStraight(Vec2 a, Vec2 b, std::vector<CubicBezier>& out) {
  if (!(a == b)) out.push_back(straightSegment(a, b));
}

// The cap at an end frame from envelope point `from` to `to`, outward along
// `outward` (c' at the end, -c' at the start).
void appendCap(const Frame& e, Vec2 from, Vec2 to, Vec2 outward, CapStyle cap, double tolerance,
               std::vector<CubicBezier>& out) {
  const dbsc_detail::Sample s{e.t, e.disk, {}};
  switch (cap) {
    case CapStyle::Round:
      appendArcBeziers(e.disk.centre, e.disk.radius, from, to, outward, tolerance, out);
      break;
    case CapStyle::Butt:
      appendStraight(from, to, out);
      break;
    case CapStyle::Square: {
      const dbsc_detail::SquareCorners q = dbsc_detail::squareCorners(s, from, to, outward);
      appendStraight(from, q.first, out);
      appendStraight(q.first, q.second, out);
      appendStraight(q.second, to, out);
      break;
    }
  }
}

void appendReversed(const std::vector<CubicBezier>& pieces, std::vector<CubicBezier>& out) {
  for (auto it = pieces.rbegin(); it != pieces.rend(); ++it) out.push_back({it->p3, it->p2, it->p1, it->p0});
}

// One contour, moved in (a braced list would copy it).
std::vector<BezierContour> single(BezierContour&& contour) {
  std::vector<BezierContour> out;
  out.push_back(std::move(contour));
  return out;
}

// Shared endpoints exactly (they agree to rounding already).
void closeUp(BezierContour& path) {
  for (std::size_t i = 1; i < path.size(); ++i) path[i].p0 = path[i - 1].p3;
  if (!path.empty()) path.back().p3 = path.front().p0;
}

}  // namespace

std::vector<BezierContour> outlineContours(const DiskBSpline& curve, double tolerance, CapStyle cap) {
  dbsc_detail::checkTolerance("Bézier outline", curve, tolerance);
  thread_local Workspace work;
  const Pieces& pieces = work.pieces;
  dbsc_detail::decompose(curve, work.pieces);
  Largest largest;
  validRuns(pieces, largest, work.runs);
  const Runs& runs = work.runs;
  if (runs.intervals.empty()) {
    // No envelope point anywhere (every piece was sampled): the circle of
    // the largest sampled disk.
    const Vec2 c = largest.centre;
    const double r = largest.radius;
    BezierContour circle;
    const Vec2 start = c + Vec2{r, 0}, opposite = c - Vec2{r, 0};
    appendArcBeziers(c, r, start, opposite, {0, 1}, tolerance, circle);
    appendArcBeziers(c, r, opposite, start, {0, -1}, tolerance, circle);
    closeUp(circle);
    return single(std::move(circle));
  }
  std::vector<CubicBezier>* sides = work.sides;
  for (int side = 0; side < 2; ++side) sides[side].clear();
  Frame first, last, previousEnd;
  for (std::size_t r = 0; r < runs.count(); ++r) {
    const Interval& head = runs.head(r);
    const Frame start = frameAt(pieces, head.piece, head.t0);
    if (r == 0) first = start;
    else
      for (int side = 0; side < 2; ++side) appendStraight(previousEnd.x[side], start.x[side], sides[side]);
    for (std::size_t k = runs.runStarts[r]; k < runs.runStarts[r + 1]; ++k) {
      const Interval& v = runs.intervals[k];
      if (!(v.t0 < v.t1)) continue;
      // The previous interval's end frame serves again where the curve is C²
      // across the knot between them (same position, tangent and c'', r'').
      Frame f[9];
      const bool reuse = k > runs.runStarts[r] && runs.intervals[k - 1].t0 < runs.intervals[k - 1].t1 &&
                         pieces.smooth[std::size_t(v.piece) - 1];
      f[0] = k == runs.runStarts[r] ? start : reuse ? previousEnd : frameAt(pieces, v.piece, v.t0);
      for (int j = 1; j <= 8; ++j) f[j] = frameAt(pieces, v.piece, j == 8 ? v.t1 : v.t0 + (v.t1 - v.t0) * j / 8);
      fitSides(pieces, v.piece, f, 3u, tolerance, 0, sides);
      previousEnd = f[8];
    }
    const Interval& tail = runs.tail(r);
    if (!(tail.t0 < tail.t1)) previousEnd = frameAt(pieces, tail.piece, tail.t1);
  }
  last = previousEnd;
  if (curve.closed) {
    // Loops: the last run joins the first across the seam unless it runs
    // through it (then the two points are the same).
    const bool throughSeam = runs.intervals.front().t0 == pieces.start.front() &&
                             runs.intervals.back().t1 == pieces.start.back();
    if (!throughSeam)
      for (int side = 0; side < 2; ++side) appendStraight(last.x[side], first.x[side], sides[side]);
    BezierContour left = sides[0], right;
    appendReversed(sides[1], right);
    closeUp(left);
    closeUp(right);
    std::vector<BezierContour> out;
    for (BezierContour* loop : {&left, &right})
      if (!loop->empty()) out.push_back(std::move(*loop));
    return out;
  }
  BezierContour path;
  path.reserve(sides[0].size() + sides[1].size() + 8);
  path = sides[0];
  appendCap(last, last.x[0], last.x[1], last.disk.dcentre, cap, tolerance, path);
  appendReversed(sides[1], path);
  appendCap(first, first.x[1], first.x[0], -1.0 * first.disk.dcentre, cap, tolerance, path);
  closeUp(path);
  return single(std::move(path));
}

std::vector<std::vector<BezierContour>> outlineContours(const std::vector<DiskBSpline>& curves, double tolerance,
                                                       CapStyle cap) {
  std::vector<std::vector<BezierContour>> out(curves.size());
  // Every curve runs; the error of the lowest failing index is rethrown, so
  // the message does not depend on the thread count either.
  std::mutex guard;
  std::size_t failed = curves.size();
  std::exception_ptr error;
  detail::parallelFor(curves.size(), 16, [&](std::size_t i) {
    try {
      out[i] = outlineContours(curves[i], tolerance, cap);
    } catch (...) {
      const std::lock_guard<std::mutex> lock(guard);
      if (i < failed) failed = i, error = std::current_exception();
    }
  });
  if (error) std::rethrow_exception(error);
  return out;
}

BezierContour outlineBeziers(const DiskBSpline& curve, double tolerance, CapStyle cap) {
  std::vector<BezierContour> contours = outlineContours(curve, tolerance, cap);
  if (contours.size() == 1) return std::move(contours.front());
  // Two loops: a bridge from the first loop's start to the second's and back.
  BezierContour path = contours[0];
  const Vec2 a = contours[0].front().p0, b = contours[1].front().p0;
  path.push_back(straightSegment(a, b));
  path.insert(path.end(), contours[1].begin(), contours[1].end());
  path.push_back(straightSegment(b, a));
  return path;
}

}  // namespace photic
