// The surface facts the line-sample test relies on (docs/visibility.md):
// which components are closed and which way they face, the local edge
// length, and smooth contours of coarse closed surfaces, whose samples lie
// on faces that the neighbouring faces graze — the case of issue 7, where
// a contour piece was hidden by its own neighbourhood.
#include <gtest/gtest.h>

#include <cmath>

#include "photic/geometry/Geometry.h"
#include "photic/lines/contours.h"
#include "photic/lines/mesh_features.h"
#include "photic/visibility/visibility.h"
#include "visibility/test_meshes.h"

namespace photic {
namespace {

using testmesh::kPi;

TriMesh flipped(TriMesh m) {
  for (auto& f : m.faces) std::swap(f[1], f[2]);
  return m;
}

TEST(VisibilitySides, ClosedComponentsAndTheirOrientation) {
  TriMesh mesh = testmesh::uvSphere({0, 0, 0}, 1.0, 8, 12).mesh;
  const int sphereFaces = int(mesh.faces.size());
  testmesh::append(mesh, flipped(testmesh::uvSphere({3, 0, 0}, 0.5, 8, 12).mesh));
  testmesh::append(mesh, testmesh::plane(1.0, 2, -2.0).mesh);
  OcclusionTester tester(mesh);
  EXPECT_EQ(tester.closedOrientation(0), 1);                    // outward sphere
  EXPECT_EQ(tester.closedOrientation(sphereFaces), -1);         // the flipped one
  EXPECT_EQ(tester.closedOrientation(2 * sphereFaces), 0);      // the open plane
  EXPECT_EQ(tester.closedOrientation(-1), 0);
  EXPECT_EQ(tester.closedOrientation(int(mesh.faces.size())), 0);

  // One flipped face makes its component inconsistent: nothing is known.
  TriMesh broken = testmesh::uvSphere({0, 0, 0}, 1.0, 8, 12).mesh;
  std::swap(broken.faces[5][1], broken.faces[5][2]);
  OcclusionTester t2(broken);
  EXPECT_EQ(t2.closedOrientation(0), 0);

  // The longest edge of a plane face (1 × 1 cells) is the diagonal.
  EXPECT_NEAR(tester.localEdgeLength(2 * sphereFaces), std::sqrt(2.0), 1e-6);
}

TEST(VisibilitySides, InwardFacingSolidIsSeenFromOutside) {
  // The same arcs as the self-occlusion test, on a sphere whose faces (and so
  // whose interpolated normals) point inward, as in a mesh saved inside out.
  TriMesh sphere = flipped(testmesh::uvSphere({0, 0, 0}, 1.0, 32, 64).mesh);
  OcclusionTester tester(sphere);
  Camera cam;
  cam.projection = Camera::Projection::Orthographic;
  cam.eye = {0, 0, 5};
  auto arc = [](double z) {
    LineSet s;
    Polyline p;
    const double rr = std::sqrt(1 - z * z);
    for (int k = 0; k <= 40; ++k) {
      const double t = kPi * (0.2 + 0.6 * k / 40.0);
      const Vec3 q{rr * std::cos(t), rr * std::sin(t), z};
      p.vertices.push_back({q, -1.0 * q, 1.0, -1});
    }
    s.lines.push_back(p);
    return s;
  };
  const double mel = testmesh::meanEdgeLength(sphere);
  const VisibleLines near = splitByVisibility(arc(0.6), tester, cam, mel);
  const VisibleLines far = splitByVisibility(arc(-0.6), tester, cam, mel);
  EXPECT_EQ(near.visible.size(), 1u);
  EXPECT_TRUE(near.hidden.empty());
  EXPECT_EQ(far.hidden.size(), 1u);
  EXPECT_TRUE(far.visible.empty());
}

double visibleShare(const VisibleLines& v) {
  double vis = 0, all = 0;
  for (const auto& p : v.visible) vis += polylineLength(p);
  all = vis;
  for (const auto& p : v.hidden) all += polylineLength(p);
  return all > 0 ? vis / all : 0;
}

TEST(VisibilitySides, SmoothContoursOfConvexSolidsAreVisible) {
  // Nothing of a convex solid can hide its own contour. Coarse and
  // anisotropic tessellations (a band of long faces where the local edge is
  // several times the mean) from views that put the contour inside faces.
  for (auto [stacks, slices] : {std::pair{8, 12}, std::pair{6, 64}, std::pair{40, 10}}) {
    Geometry g(testmesh::uvSphere({0, 0, 0}, 1.0, stacks, slices).mesh);
    OcclusionTester tester(g.mesh());
    for (double az : {0.0, 17.0, 40.0, 71.0})
      for (double el : {0.0, 23.0, 55.0}) {
        const Camera cam = orbitCamera({0, 0, 0}, az, el, 4.0);
        const VisibleLines v = splitByVisibility(smoothContours(g, cam), tester, cam, g.meanEdgeLength());
        ASSERT_FALSE(v.visible.empty());
        EXPECT_DOUBLE_EQ(visibleShare(v), 1.0) << stacks << "x" << slices << " az " << az << " el " << el;
      }
  }
}

TEST(VisibilitySides, ContourBehindAnotherSolidIsHidden) {
  // The lift must not let a contour peek past a real occluder: a small
  // sphere right in front of a big one hides the part of the big one's
  // contour it covers, and the contour is visible elsewhere.
  TriMesh mesh = testmesh::uvSphere({0, 0, 0}, 1.0, 24, 48).mesh;
  testmesh::append(mesh, testmesh::uvSphere({1.0, 0, 1.6}, 0.4, 16, 32).mesh);
  Geometry g(mesh);
  OcclusionTester tester(g.mesh());
  Camera cam;
  cam.projection = Camera::Projection::Orthographic;
  cam.eye = {0, 0, 5};
  const VisibleLines v = splitByVisibility(smoothContours(g, cam), tester, cam, g.meanEdgeLength());
  // The big sphere's rim is the unit circle z = 0; the small sphere covers
  // it where (x - 1)² + y² < 0.4².
  double hiddenOnRim = 0;
  for (const auto& p : v.hidden)
    for (const auto& q : p.vertices) {
      EXPECT_LT(std::hypot(q.position.x - 1.0, q.position.y), 0.4 + 0.02) << q.position.x << "," << q.position.y;
      hiddenOnRim += std::abs(q.position.z) < 0.1 ? 1 : 0;
    }
  EXPECT_GT(hiddenOnRim, 0);
  for (const auto& p : v.visible)
    for (const auto& q : p.vertices)
      if (std::abs(q.position.z) < 0.1) EXPECT_GT(std::hypot(q.position.x - 1.0, q.position.y), 0.4 - 0.02);
}


// A unit cube, faces counter-clockwise seen from outside.
TriMesh cube() {
  TriMesh m;
  for (int i = 0; i < 8; ++i) m.positions.push_back({double(i & 1), double(i >> 1 & 1), double(i >> 2 & 1)});
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    m.faces.push_back({q[0], q[1], q[2]});
    m.faces.push_back({q[0], q[2], q[3]});
  }
  return m;
}

TEST(VisibilitySides, CreasesAreSeenThroughTheWedgeOfTheirFaces) {
  // Seen from (+x, +y, +z) the cube shows three faces: of its twelve edges,
  // the three between two of them and the six between one of them and a
  // face turned away are visible, the three between two faces turned away
  // are hidden. The corner normals (the mean of three faces) say nothing of
  // that; every edge is its own chain, both samples at corners.
  Geometry g(cube());
  OcclusionTester tester(g.mesh());
  Camera cam;
  cam.projection = Camera::Projection::Orthographic;
  cam.eye = {4, 3, 5};
  cam.target = {0.5, 0.5, 0.5};
  const VisibleLines k = splitByVisibility(creases(g), tester, cam, g.meanEdgeLength());
  EXPECT_NEAR(totalLength(k.visible), 9.0, 1e-9);
  EXPECT_NEAR(totalLength(k.hidden), 3.0, 1e-9);
  for (const auto& l : k.hidden)
    for (const auto& v : l.vertices) EXPECT_TRUE(v.position.x < 1e-9 || v.position.y < 1e-9 || v.position.z < 1e-9);
}

TEST(VisibilitySides, FoldOfAnOpenSheetIsSeenFromBothSides) {
  // A roof of two planks meeting at a ridge along y: open, so the ridge
  // shows from above (its convex side) and from below (into the fold).
  TriMesh roof;
  roof.positions = {{-1, 0, 0}, {0, 0, 0.5}, {1, 0, 0}, {-1, 1, 0}, {0, 1, 0.5}, {1, 1, 0}};
  roof.faces = {{0, 1, 4}, {0, 4, 3}, {1, 2, 5}, {1, 5, 4}};
  Geometry g(roof);
  OcclusionTester tester(g.mesh());
  const LineSet ridge = creases(g);
  ASSERT_EQ(ridge.lines.size(), 1u);
  for (double z : {4.0, -4.0}) {
    Camera cam;
    cam.projection = Camera::Projection::Orthographic;
    cam.eye = {0.3, 0.5, z};
    cam.target = {0, 0.5, 0.2};
    cam.up = {0, 1, 0};
    const VisibleLines k = splitByVisibility(ridge, tester, cam, g.meanEdgeLength());
    EXPECT_NEAR(totalLength(k.visible), 1.0, 1e-9) << z;
    EXPECT_TRUE(k.hidden.empty()) << z;
  }
}

}  // namespace
}  // namespace photic
