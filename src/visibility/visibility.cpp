// splitByVisibility: SPEC 3 asks visibility per line sample along the 3D
// polyline, with polylines split where it changes, so that the result holds
// for vector output at any resolution. Each vertex is tested with an
// occlusion ray; inside a segment whose ends disagree, bisection places the
// change, and both pieces share the interpolated split vertex.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "photic/core/error.h"
#include "photic/lines/extract.h"
#include "photic/visibility/visibility.h"

namespace photic {

namespace {

struct Pieces {
  std::vector<Polyline> visible;
  std::vector<Polyline> hidden;
  std::vector<PieceSource> visibleSource, hiddenSource;
};

// The split vertex at parameter t on the segment a→b. The normal is
// renormalised because a chord of unit vectors is shorter than one. The face
// is a's: a LineVertex carries the face of its following segment, and the
// whole segment a→b, split point included, lies on that face.
LineVertex interpolate(const LineVertex& a, const LineVertex& b, double t) {
  LineVertex v;
  v.position = a.position + (b.position - a.position) * t;
  Vec3 n = normalized(a.normal + (b.normal - a.normal) * t);
  v.normal = squaredNorm(n) > 0 ? n : (t < 0.5 ? a.normal : b.normal);
  v.gradientMagnitude = a.gradientMagnitude + (b.gradientMagnitude - a.gradientMagnitude) * t;
  v.face = a.face;
  // Between two vertices along one mesh edge the point lies on that edge.
  v.alongEdge = a.alongEdge && b.alongEdge;
  return v;
}

class LineSplitter {
 public:
  LineSplitter(const OcclusionTester& tester, const Camera& camera, const SurfaceTest& test, int steps)
      : tester_(tester), camera_(camera), test_(test), steps_(steps) {}

  void split(const Polyline& line, std::size_t source, Pieces& out) {
    const auto& v = line.vertices;
    const std::size_t n = v.size();
    if (n < 2) return;  // SPEC 3 pieces are polylines: one vertex draws nothing

    vis_.resize(n);
    tester_.visible(v, camera_, test_, vis_);

    const std::size_t segments = line.closed ? n : n - 1;
    std::size_t firstChange = segments;
    for (std::size_t i = 0; i < segments; ++i)
      if (vis_[i] != vis_[(i + 1) % n]) {
        firstChange = i;
        break;
      }
    if (firstChange == segments) {
      // One visibility along the whole line: it is kept as it is, and a loop
      // stays closed.
      (vis_[0] ? out.visible : out.hidden).push_back(line);
      (vis_[0] ? out.visibleSource : out.hiddenSource).push_back({source, 0.0});
      return;
    }

    // Arc length of each source vertex, for where the pieces start; a loop's
    // closing segment ends at `loop`.
    arc_.resize(n);
    arc_[0] = 0;
    for (std::size_t i = 1; i < n; ++i) arc_[i] = arc_[i - 1] + norm(v[i].position - v[i - 1].position);
    const double loop = arc_[n - 1] + norm(v[0].position - v[n - 1].position);
    auto arcAt = [&](std::size_t i, double t) {  // on segment i → i+1 (mod n)
      const std::size_t next = (i + 1) % n;
      return arc_[i] + t * ((next == 0 ? loop : arc_[next]) - arc_[i]);
    };

    Polyline piece;
    piece.strength = line.strength;
    double start = 0;
    auto emit = [&](bool visible, double nextStart) {
      if (piece.vertices.size() >= 2) {
        (visible ? out.visible : out.hidden).push_back(piece);
        (visible ? out.visibleSource : out.hiddenSource).push_back({source, start});
      }
      piece.vertices.clear();
      start = nextStart;
    };

    if (!line.closed) {
      piece.vertices.push_back(v[0]);
      for (std::size_t i = 0; i + 1 < n; ++i) {
        if (vis_[i] != vis_[i + 1]) {
          const auto [x, t] = splitVertex(v[i], v[i + 1], vis_[i] != 0);
          piece.vertices.push_back(x);
          emit(vis_[i] != 0, arcAt(i, t));
          piece.vertices.push_back(x);
        }
        piece.vertices.push_back(v[i + 1]);
      }
      emit(vis_[n - 1] != 0, 0);
      return;
    }

    // A loop is rotated to begin at its first visibility change, so every
    // piece is bounded by changes and the last piece ends where the first
    // began; walking all n segments from there returns to that split vertex.
    // A piece starting after the walk passed the source's first vertex
    // starts past the loop's length (PieceOrigin).
    const std::size_t k = firstChange;
    const auto [first, tFirst] = splitVertex(v[k], v[(k + 1) % n], vis_[k] != 0);
    start = arcAt(k, tFirst);
    piece.vertices.push_back(first);
    for (std::size_t j = 1; j <= n; ++j) {
      const std::size_t i = (k + j) % n;
      const std::size_t next = (i + 1) % n;
      piece.vertices.push_back(v[i]);
      if (vis_[i] != vis_[next]) {
        if (i == k) {
          piece.vertices.push_back(first);
          emit(vis_[i] != 0, 0);
        } else {
          const auto [x, t] = splitVertex(v[i], v[next], vis_[i] != 0);
          piece.vertices.push_back(x);
          emit(vis_[i] != 0, arcAt(i, t) + (i < k ? loop : 0));
          piece.vertices.push_back(x);
        }
      }
    }
  }

 private:
  // Bisection on a→b where a has visibility `visibleA` and b the other: each
  // step halves the interval that holds the change, and the split is the
  // middle of the last interval, so its error is at most |ab| / 2^(steps+1).
  // Returns the vertex and its parameter on a→b.
  std::pair<LineVertex, double> splitVertex(const LineVertex& a, const LineVertex& b, bool visibleA) const {
    double lo = 0, hi = 1;
    for (int s = 0; s < steps_; ++s) {
      const double mid = 0.5 * (lo + hi);
      if (tester_.visible(interpolate(a, b, mid), camera_, test_) == visibleA)
        lo = mid;
      else
        hi = mid;
    }
    const double t = 0.5 * (lo + hi);
    return {interpolate(a, b, t), t};
  }

  const OcclusionTester& tester_;
  const Camera& camera_;
  SurfaceTest test_;
  int steps_;
  std::vector<std::uint8_t> vis_;
  std::vector<double> arc_;
};

// Lines along mesh edges (mesh contours, boundaries, creases) are tested
// from the wedge between their edge's faces that the viewer looks through
// (SurfaceTest::alongEdges); so are the vertices of other types marked
// LineVertex::alongEdge (smooth contours on creases), vertex by vertex. Smooth contours, where n·v = 0 tells no side,
// show when either side of an open surface does (so do edge lines whose
// samples lie on no edge of their face). Smooth contours lie exactly on the
// visibility boundary (SPEC 3) and have their own lift. Apparent ridges run
// along the contour on both of its sides (q1 grows without bound there,
// feature-lines.md), and ridges and valleys often cross it just past a rim
// (mushroom's cap): they are tested from either side like a contour (on a
// closed solid from the outside, rather than hidden without a ray on back
// faces; on an open surface from the other side too), so next to the
// contour the lifted ray clears the surface, as rtsc's depth offset lets
// them through, and farther back it is blocked. On a closed solid, ridges
// and valleys on faces turned away at all three corners are culled first,
// as rtsc culls them (SurfaceTest::cullBackFaces).
SurfaceTest surfaceTestFor(LineType type, const VisibilityParameters& params) {
  const LineTypeInfo& info = lineTypeInfo(type);
  SurfaceTest test;
  test.lift = info.contourLift ? params.contourOffset : params.offset;
  test.eitherSide = info.eitherSide;
  test.alongEdges = info.alongEdges;
  return test;
}

void validate(double meanEdgeLength, const VisibilityParameters& params) {
  if (!std::isfinite(meanEdgeLength) || meanEdgeLength < 0)
    throw ParameterError("visibility: mean edge length must be finite and >= 0, got " +
                         std::to_string(meanEdgeLength));
  if (!std::isfinite(params.offset) || params.offset < 0)
    throw ParameterError("visibility: offset must be finite and >= 0, got " + std::to_string(params.offset));
  if (!std::isfinite(params.contourOffset) || params.contourOffset < 0)
    throw ParameterError("visibility: contour offset must be finite and >= 0, got " +
                         std::to_string(params.contourOffset));
  if (params.refinementSteps < 0 || params.refinementSteps > 60)
    throw ParameterError("visibility: refinement steps must be in [0, 60], got " +
                         std::to_string(params.refinementSteps));
}

}  // namespace

double viewDepth(const Camera& camera, Vec3 p) {
  return camera.isPerspective() ? norm(p - camera.eye) : dot(p - camera.eye, camera.forward());
}

PieceOrigin pieceOrigin(const Polyline& piece, const PieceSource& source, const Camera& camera) {
  PieceOrigin o{source.source, {}, {}};
  const auto& v = piece.vertices;
  o.arcLength.reserve(v.size());
  o.depth.reserve(v.size());
  double s = source.startArcLength;
  for (std::size_t i = 0; i < v.size(); ++i) {
    // A piece's vertices are source vertices and split points on the source's
    // segments, so its own segment lengths add up to the source's arc length.
    if (i > 0) s += norm(v[i].position - v[i - 1].position);
    o.arcLength.push_back(s);
    o.depth.push_back(viewDepth(camera, v[i].position));
  }
  return o;
}

VisibleLines splitByVisibility(const LineSet& lines, const OcclusionTester& tester, const Camera& camera,
                               double meanEdgeLength, const VisibilityParameters& params,
                               const std::vector<Vec3>* vertexNormals) {
  validate(meanEdgeLength, params);
  SurfaceTest test = surfaceTestFor(lines.type, params);
  test.fallbackEdgeLength = meanEdgeLength;
  // rtsc's back-face culling of ridges and valleys (SurfaceTest::cullBackFaces).
  test.vertexNormals = vertexNormals;
  test.cullBackFaces = vertexNormals && lineTypeInfo(lines.type).cullBackFaces;

  // Each polyline is split independently into its own slot, and the slots are
  // joined in polyline order afterwards: the output does not depend on how
  // TBB distributes the work.
  std::vector<Pieces> perLine(lines.lines.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, lines.lines.size(), 8),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      LineSplitter splitter(tester, camera, test, params.refinementSteps);
                      for (std::size_t i = range.begin(); i != range.end(); ++i)
                        splitter.split(lines.lines[i], i, perLine[i]);
                    });

  VisibleLines result;
  result.type = lines.type;
  std::size_t nv = 0, nh = 0;
  for (const auto& p : perLine) {
    nv += p.visible.size();
    nh += p.hidden.size();
  }
  result.visible.reserve(nv);
  result.hidden.reserve(nh);
  result.visibleSource.reserve(nv);
  result.hiddenSource.reserve(nh);
  for (auto& p : perLine) {
    for (auto& l : p.visible) result.visible.push_back(std::move(l));
    for (auto& l : p.hidden) result.hidden.push_back(std::move(l));
    result.visibleSource.insert(result.visibleSource.end(), p.visibleSource.begin(), p.visibleSource.end());
    result.hiddenSource.insert(result.hiddenSource.end(), p.hiddenSource.begin(), p.hiddenSource.end());
  }
  return result;
}

}  // namespace photic
