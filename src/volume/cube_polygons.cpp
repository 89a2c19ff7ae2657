// The cube polygons of marching cubes, derived face by face (SPEC §1.7,
// docs/volumes.md). On each face the level crosses the edges whose ends lie on
// different sides; walking the face's boundary counter-clockwise seen from
// outside the cube, the crossings alternate between entering the inside
// corners and leaving them, and a segment that keeps the inside on its right
// runs from an entering crossing to a leaving one. Every crossed cube edge
// belongs to two faces and is entering in one of them and leaving in the
// other (the faces walk it in opposite directions), so the segments chain
// into closed loops around the cube, each consistently oriented.
#include "cube_polygons.h"

#include <algorithm>
#include <cmath>

namespace photic::detail {

namespace {

constexpr int edgeId(int axis, int start) {
  const int r = ((start >> ((axis + 1) % 3)) & 1) | (((start >> ((axis + 2) % 3)) & 1) << 1);
  return axis * 4 + r;
}

// Face f's corners counter-clockwise seen from outside the cube, and edge k
// between corners k and k + 1. The face's (u, v) axes are chosen so that
// u × v is the outward normal: (a + 1, a + 2) on the far side of axis a,
// swapped on the near side.
struct Face {
  std::array<int, 4> corners;
  std::array<int, 4> edges;
};

constexpr std::array<Face, 6> makeFaces() {
  std::array<Face, 6> faces{};
  for (int f = 0; f < 6; ++f) {
    const int a = f / 2, s = f % 2;
    const int u = s ? (a + 1) % 3 : (a + 2) % 3, v = s ? (a + 2) % 3 : (a + 1) % 3;
    const int square[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (int k = 0; k < 4; ++k) faces[f].corners[k] = (s << a) | (square[k][0] << u) | (square[k][1] << v);
    for (int k = 0; k < 4; ++k) {
      const int c0 = faces[f].corners[k], c1 = faces[f].corners[(k + 1) % 4];
      const int diff = c0 ^ c1;
      const int axis = diff == 1 ? 0 : (diff == 2 ? 1 : 2);
      faces[f].edges[k] = edgeId(axis, c0 & c1);
    }
  }
  return faces;
}

constexpr std::array<Face, 6> kFaces = makeFaces();

bool inside(int code, int corner) { return (code >> corner) & 1; }

struct CaseTable {
  std::array<CubePolygons, 256> polygons;
  std::array<std::uint8_t, 256> ambiguous;
};

const CaseTable& caseTable() {
  static const CaseTable table = [] {
    CaseTable t{};
    for (int code = 0; code < 256; ++code) {
      t.ambiguous[code] = ambiguousFaces(code);
      if (!t.ambiguous[code]) t.polygons[code] = polygonise(code, 0);
    }
    return t;
  }();
  return table;
}

}  // namespace

std::uint8_t ambiguousFaces(int code) {
  std::uint8_t mask = 0;
  for (int f = 0; f < 6; ++f) {
    const auto& q = kFaces[f].corners;
    const bool h0 = inside(code, q[0]), h1 = inside(code, q[1]);
    if (h0 == inside(code, q[2]) && h1 == inside(code, q[3]) && h0 != h1) mask |= std::uint8_t(1 << f);
  }
  return mask;
}

CubePolygons polygonise(int code, std::uint8_t joined) {
  std::array<int, 12> next;
  next.fill(-1);
  const std::uint8_t ambiguous = ambiguousFaces(code);
  for (int f = 0; f < 6; ++f) {
    const Face& face = kFaces[f];
    std::array<bool, 4> crossed;
    for (int k = 0; k < 4; ++k) crossed[k] = inside(code, face.corners[k]) != inside(code, face.corners[(k + 1) % 4]);
    // An entering crossing joins the next crossing counter-clockwise, which
    // cuts off the inside corner it enters; on a face whose inside corners
    // are joined it turns the other way and cuts off the outside corners.
    const int turn = ((ambiguous & joined) >> f) & 1 ? 3 : 1;
    for (int k = 0; k < 4; ++k) {
      if (!crossed[k] || inside(code, face.corners[k])) continue;
      int m = (k + turn) % 4;
      while (!crossed[m]) m = (m + turn) % 4;
      next[face.edges[k]] = face.edges[m];
    }
  }
  CubePolygons out;
  std::array<int, 12> polygonOf;
  polygonOf.fill(-1);
  int n = 0;
  for (int e = 0; e < 12; ++e) {
    if (next[e] < 0 || polygonOf[e] >= 0) continue;
    out.start[out.count] = std::uint8_t(n);
    for (int x = e; polygonOf[x] < 0; x = next[x]) {
      polygonOf[x] = out.count;
      out.edges[n++] = std::uint8_t(x);
    }
    ++out.count;
  }
  out.start[out.count] = std::uint8_t(n);
  for (int f = 0; f < 6; ++f) {
    if (!((ambiguous >> f) & 1)) continue;
    const auto& e = kFaces[f].edges;
    // Both segments lie in one polygon when their four edges do.
    if (polygonOf[e[0]] == polygonOf[e[1]] && polygonOf[e[1]] == polygonOf[e[2]] && polygonOf[e[2]] == polygonOf[e[3]])
      out.centred |= std::uint8_t(1 << polygonOf[e[0]]);
  }
  return out;
}

const CubePolygons* cachedPolygons(int code) {
  const CaseTable& t = caseTable();
  return t.ambiguous[code] ? nullptr : &t.polygons[code];
}

std::uint8_t joinedFaces(const std::array<float, 8>& values, double isovalue, std::uint8_t ambiguous) {
  std::uint8_t joined = 0;
  for (int f = 0; f < 6; ++f) {
    if (!((ambiguous >> f) & 1)) continue;
    const auto& q = kFaces[f].corners;
    // With a, d the offsets from the isovalue of one diagonal pair and b, c
    // of the other, the saddle value minus the isovalue is
    // (ad − bc) / (a + d − b − c), whose denominator has the sign of the
    // inside pair's side; so the inside pair is joined when its product is at
    // least the outside pair's. Products of the pairs do not depend on which
    // cube lists the face's corners in which order.
    const double a = double(values[q[0]]) - isovalue, d = double(values[q[2]]) - isovalue;
    const double b = double(values[q[1]]) - isovalue, c = double(values[q[3]]) - isovalue;
    const bool firstPairInside = a >= 0;
    const double insideProduct = firstPairInside ? a * d : b * c, outsideProduct = firstPairInside ? b * c : a * d;
    if (insideProduct >= outsideProduct) joined |= std::uint8_t(1 << f);
  }
  return joined;
}

namespace {

// 1 for an equilateral triangle, 0 for a degenerate one.
double triangleQuality(Vec3 a, Vec3 b, Vec3 c) {
  const double edges = squaredNorm(b - a) + squaredNorm(c - b) + squaredNorm(a - c);
  return edges > 0 ? 2 * std::sqrt(3.0) * norm(cross(b - a, c - a)) / edges : 0;
}

}  // namespace

int triangulatePolygon(const Vec3* p, int n, std::array<int, 3>* triangles) {
  if (n == 3) {
    triangles[0] = {0, 1, 2};
    return 1;
  }
  // Max-min over the triangulations of the sub-polygons i..j (Klincsek's
  // dynamic programme): at most 12 vertices, so a few hundred quality
  // evaluations for the largest polygon and four for a quadrilateral.
  double best[12][12];
  int split[12][12];
  for (int gap = 2; gap < n; ++gap)
    for (int i = 0; i + gap < n; ++i) {
      const int j = i + gap;
      best[i][j] = -1;
      for (int k = i + 1; k < j; ++k) {
        double q = triangleQuality(p[i], p[k], p[j]);
        if (k - i > 1) q = std::min(q, best[i][k]);
        if (j - k > 1) q = std::min(q, best[k][j]);
        if (q > best[i][j]) {
          best[i][j] = q;
          split[i][j] = k;
        }
      }
    }
  int count = 0;
  std::array<std::array<int, 2>, 12> stack;
  int top = 0;
  stack[top++] = {0, n - 1};
  while (top > 0) {
    const auto [i, j] = stack[--top];
    const int k = split[i][j];
    triangles[count++] = {i, k, j};
    if (k - i > 1) stack[top++] = {i, k};
    if (j - k > 1) stack[top++] = {k, j};
  }
  return count;
}

}  // namespace photic::detail
