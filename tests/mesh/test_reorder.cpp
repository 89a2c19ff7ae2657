// Renumbering for locality keeps the surface and its orientation.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <set>

#include "photic/mesh/reorder.h"
#include "photic/mesh/subdivide.h"

using namespace photic;

namespace {
TriMesh octahedron() {
  TriMesh m;
  m.positions = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  m.faces = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  return m;
}

// Each face as its corner positions, rotated to start at the smallest corner
// (so orientation is part of the key and a flipped face would not match).
std::multiset<std::array<double, 9>> orientedFaces(const TriMesh& m) {
  std::multiset<std::array<double, 9>> out;
  for (const auto& f : m.faces) {
    std::array<std::array<double, 3>, 3> c;
    for (int i = 0; i < 3; ++i) c[i] = {m.positions[f[i]].x, m.positions[f[i]].y, m.positions[f[i]].z};
    const int s = int(std::min_element(c.begin(), c.end()) - c.begin());
    std::array<double, 9> key;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) key[3 * i + j] = c[(s + i) % 3][j];
    out.insert(key);
  }
  return out;
}
}  // namespace

TEST(Reorder, SameOrientedSurfaceAndNeighboursCloser) {
  const TriMesh original = loopSubdivide(octahedron(), 4);
  TriMesh m = original;
  reorderForLocality(m);
  ASSERT_EQ(m.positions.size(), original.positions.size());
  EXPECT_EQ(orientedFaces(m), orientedFaces(original));
  // Faces follow their smallest vertex index.
  for (std::size_t f = 1; f < m.faces.size(); ++f)
    EXPECT_LE(*std::min_element(m.faces[f - 1].begin(), m.faces[f - 1].end()),
              *std::min_element(m.faces[f].begin(), m.faces[f].end()));
  // The point of it: the index span of a face (a proxy for cache distance) shrinks.
  auto meanSpan = [](const TriMesh& t) {
    double s = 0;
    for (const auto& f : t.faces) s += *std::max_element(f.begin(), f.end()) - *std::min_element(f.begin(), f.end());
    return s / double(t.faces.size());
  };
  EXPECT_LT(meanSpan(m), 0.5 * meanSpan(original));
  // Deterministic.
  TriMesh again = original;
  reorderForLocality(again);
  EXPECT_EQ(again.faces, m.faces);
}
