// Internal: where the level of a sampled field meets one grid cube, as closed
// polygons through the cube's crossed edges (marching cubes, SPEC §1.7,
// docs/volumes.md). The polygons are derived here from the cube's geometry,
// face by face, rather than read from a published case table, so that every
// choice (which corners count as inside, how an ambiguous face is split, how
// the loops are oriented) is the one stated below and nothing else.
#pragma once
#include <array>
#include <cstdint>

#include "photic/core/vec.h"

namespace photic::detail {

// Corner c of the unit cube sits at (c & 1, (c >> 1) & 1, (c >> 2) & 1).
// Edge e runs along axis e / 4 from its low corner cubeEdgeStart(e) to
// cubeEdgeStart(e) | (1 << axis); bit 0 of e % 4 is the offset along axis
// (axis + 1) % 3, bit 1 the offset along (axis + 2) % 3.
constexpr int cubeEdgeAxis(int e) { return e / 4; }
constexpr int cubeEdgeStart(int e) {
  const int a = e / 4, r = e % 4;
  return ((r & 1) << ((a + 1) % 3)) | ((r >> 1) << ((a + 2) % 3));
}

// The polygons of one cube. Each lists cube edge ids (one vertex per crossed
// edge) in the order that makes it counter-clockwise seen from the low-value
// side, so the right-hand normal points from high values toward low.
struct CubePolygons {
  static constexpr int kMaxPolygons = 4;  // four separated corners of a checkerboard
  std::array<std::uint8_t, 12> edges{};   // every polygon's edges, one after another
  std::array<std::uint8_t, kMaxPolygons + 1> start{};  // polygon p is edges[start[p], start[p + 1])
  std::uint8_t count = 0;
  // Bit p: polygon p runs through both segments of one ambiguous face. A
  // diagonal between two of its vertices on that face could also be a
  // diagonal of the neighbouring cube's polygon, giving an edge of four
  // faces, so such a polygon is fanned round an extra centre vertex instead.
  std::uint8_t centred = 0;
};

// Bit f of the result: face f (axis f / 2, at offset f % 2 along it) has its
// two inside corners on one diagonal and the two outside ones on the other.
std::uint8_t ambiguousFaces(int code);

// The polygons for an 8-bit inside code (bit c: corner c has value ≥ the
// isovalue) and, for the ambiguous faces, bit f of `joinedFaces` set where the
// face's inside corners are joined through the face's centre.
CubePolygons polygonise(int code, std::uint8_t joinedFaces);

// The polygons of a code without an ambiguous face, computed once; null for
// a code with one (its polygons depend on the values: joinedFaces).
const CubePolygons* cachedPolygons(int code);

// The asymptotic decider: bit f set where the bilinear interpolant of face
// f's four corner values is ≥ isovalue at its saddle, so that the inside
// corners are joined across the face. It reads only that face's values, in an
// order-free form, so the two cubes sharing a face decide alike.
std::uint8_t joinedFaces(const std::array<float, 8>& values, double isovalue, std::uint8_t ambiguous);

// Splits the polygon p[0..n) into n − 2 triangles of corner indices (kept in
// the polygon's order, so orientation is kept), choosing among all
// triangulations the one whose worst triangle is best shaped. n ≤ 12.
int triangulatePolygon(const Vec3* p, int n, std::array<int, 3>* triangles);

}  // namespace photic::detail
