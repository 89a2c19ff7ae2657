// Isophotes of a unit sphere against the closed form (SPEC 2 table).
//
// Orthographic camera looking down -z, headlight l = -forward = (0, 0, 1):
// f = n·l = n_z, and on the unit sphere n = p, so f = z. The level set f = c is
// the circle z = c, at the angle arccos c from the view axis; in the image
// plane (x, y) it is a circle of radius √(1 - c²). On an icosphere the vertex
// normals are exactly radial (Max's weights), so f_v = z_v and the linear
// crossing lands on the plane z = c up to the single-precision edge parameter
// of EdgeCrossings (≈ 1e-8 of an edge); what remains is the chord's sag
// inside the sphere, which shrinks the image radius by O(h²).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "photic/geometry/Geometry.h"
#include "photic/lines/isophotes.h"
#include "support/analytic_meshes.h"

using namespace photic;

namespace {
Camera alongMinusZ() {
  Camera c;
  c.projection = Camera::Projection::Orthographic;
  c.eye = {0, 0, 5};
  return c;
}
}  // namespace

TEST(Isophotes, UnitSphereUnderHeadlightGivesCirclesAtArccosC) {
  const std::vector<double> levels = defaultIsophoteLevels();
  double previous = 1e9;
  for (int subdivisions : {3, 4, 5}) {
    Geometry g(photic::testing::icosphere(subdivisions));
    const LineSet set = isophotes(g, alongMinusZ(), MainLight::Headlight, levels);
    EXPECT_EQ(set.type, LineType::Isophote);
    ASSERT_EQ(set.lines.size(), levels.size());  // one closed loop per level, in level order
    double worstPlane = 0, worstRadius = 0;
    for (std::size_t i = 0; i < levels.size(); ++i) {
      const double c = levels[i];
      const Polyline& line = set.lines[i];
      EXPECT_TRUE(line.closed);
      for (const auto& v : line.vertices) {
        worstPlane = std::max(worstPlane, std::abs(v.position.z - c));
        worstRadius = std::max(worstRadius, std::abs(std::hypot(v.position.x, v.position.y) - std::sqrt(1 - c * c)));
      }
      // Strength density |∇f| = |∇z| on the sphere = sin of the polar angle.
      const double expectedDensity = std::sqrt(1 - c * c);
      EXPECT_NEAR(line.strength / polylineLength(line), expectedDensity, 0.05);
    }
    std::printf("sphere isophotes subdivisions=%d h=%.4f: max |z-c| = %.2e, max |r-sqrt(1-c^2)| = %.2e\n",
                subdivisions, g.meanEdgeLength(), worstPlane, worstRadius);
    EXPECT_LT(worstPlane, 1e-6);
    EXPECT_LT(worstRadius, 0.5 * previous);  // second order: ≈ 1/4 per subdivision
    previous = worstRadius;
  }
  EXPECT_LT(previous, 1e-3);
}

TEST(Isophotes, LevelsOutsideTheRangeOfFGiveNothingAndOrderIsKept) {
  Geometry g(photic::testing::icosphere(3));
  EXPECT_TRUE(isophotes(g, alongMinusZ(), MainLight::Headlight, {1.5, -1.5}).lines.empty());
  const LineSet two = isophotes(g, alongMinusZ(), MainLight::Headlight, {0.8, 0.3});
  ASSERT_EQ(two.lines.size(), 2u);
  EXPECT_NEAR(two.lines[0].vertices[0].position.z, 0.8, 1e-6);
  EXPECT_NEAR(two.lines[1].vertices[0].position.z, 0.3, 1e-6);
  EXPECT_EQ(two.candidates, 2u);
}
