// Smooth contours on creases (ContourParameters::onCreases) lie on mesh
// edges: visibility must judge them by their edge's faces, as it judges
// creases (docs/visibility.md, step 4), and not as samples of the smooth
// surface, whose averaged normals at a crease say nothing of either face.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "photic/geometry/Geometry.h"
#include "photic/lines/contours.h"
#include "photic/visibility/visibility.h"
#include "support/analytic_meshes.h"
#include "support/cameras.h"
#include "visibility/test_meshes.h"

namespace photic {
namespace {

TriMesh shifted(TriMesh m, Vec3 by) {
  for (Vec3& p : m.positions) p = p + by;
  return m;
}

Camera cornerView() { return photic::testing::lookingAtOrigin(Camera::Projection::Perspective, {5, 4, 7}); }

// The outline of a lone cube is all visible: a convex solid's outline is.
TEST(VisibilityCreases, CubeOutlineIsVisible) {
  for (int n : {1, 4}) {
    const Geometry G(photic::testing::box(n));
    const OcclusionTester tester(G.mesh());
    const Camera c = cornerView();
    LineSet creased;
    creased.type = LineType::Contour;
    for (const Polyline& l : smoothContours(G, c).lines)
      if (l.vertices.front().alongEdge) creased.lines.push_back(l);
    const VisibleLines v = splitByVisibility(creased, tester, c, G.meanEdgeLength());
    EXPECT_NEAR(totalLength(v.visible), 12.0, 1e-9) << n;
    EXPECT_EQ(totalLength(v.hidden), 0.0) << n;
  }
}

// A cube behind another, which hides part of its outline (the upper rim). The contour pieces on
// its creases come out exactly as the same polylines do as creases, and the
// zero crossings of the same line set keep the smooth-surface test.
TEST(VisibilityCreases, JudgedLikeCreases) {
  TriMesh mesh = photic::testing::box(3);
  testmesh::append(mesh, shifted(photic::testing::box(3, {0.6, 0.6, 0.6}), {0.8, 2.3, 1.1}));
  const Geometry G(mesh);
  const OcclusionTester tester(G.mesh());
  const Camera c = cornerView();
  const LineSet all = smoothContours(G, c);
  LineSet asContour, asCrease;
  asContour.type = LineType::Contour;
  asCrease.type = LineType::Crease;
  for (const Polyline& l : all.lines)
    if (l.vertices.front().alongEdge) asContour.lines.push_back(l);
  asCrease.lines = asContour.lines;
  const VisibleLines a = splitByVisibility(asContour, tester, c, G.meanEdgeLength());
  const VisibleLines b = splitByVisibility(asCrease, tester, c, G.meanEdgeLength());
  std::printf("two cubes: contours on creases %.3f visible, %.3f hidden\n", totalLength(a.visible), totalLength(a.hidden));
  EXPECT_GT(totalLength(a.hidden), 0.5) << "the front cube hides part of the back cube's outline";
  EXPECT_GT(totalLength(a.visible), 12.0);
  EXPECT_DOUBLE_EQ(totalLength(a.visible), totalLength(b.visible));
  EXPECT_DOUBLE_EQ(totalLength(a.hidden), totalLength(b.hidden));
  ASSERT_EQ(a.visible.size(), b.visible.size());
  // The mixed set: the crease pieces' figures do not change when the zero
  // crossings travel with them.
  const VisibleLines mixed = splitByVisibility(all, tester, c, G.meanEdgeLength());
  double creasedVisible = 0;
  for (const Polyline& l : mixed.visible)
    if (l.vertices.front().alongEdge && l.vertices.back().alongEdge) creasedVisible += polylineLength(l);
  EXPECT_NEAR(creasedVisible, totalLength(a.visible), 1e-9);
}

}  // namespace
}  // namespace photic
