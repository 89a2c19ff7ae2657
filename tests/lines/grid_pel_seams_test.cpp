// Geometry-image PELs across chart seams (docs/geometry-images.md): a line
// that crosses a seam is traced in both charts and joined; what is left of
// the seams are the gaps measured here, on the bunny and a genus-1 torus.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "photic/geometry/Geometry.h"
#include "photic/lighting/illumination.h"
#include "photic/lines/extract.h"
#include "photic/lines/pel_geometry_image.h"
#include "../../src/lines/seam_join.h"
#include "photic/mesh/load.h"
#include "support/analytic_meshes.h"

using namespace photic;

namespace {

struct SeamFigures {
  std::size_t seamEnds = 0, continued = 0;
  double worstGapTexels = 0;
};

// An end of an open line "at a seam" lies on a face next to another chart's
// face (an end in the chart's interior is where the line itself stops). It
// is continued when some other line passes within a texel of it: the
// neighbouring chart's piece, joined or not.
SeamFigures seams(const Geometry& g, const GeometryImage& image, const LineSet& lines) {
  const MeshTopology& topo = g.topology();
  auto atSeam = [&](int face) {
    if (face < 0) return false;
    for (int e : topo.faceEdges[std::size_t(face)])
      for (int f : topo.edgeFaces[std::size_t(e)])
        if (f >= 0 && image.faceChart[std::size_t(f)] != image.faceChart[std::size_t(face)]) return true;
    return false;
  };
  SeamFigures out;
  for (std::size_t i = 0; i < lines.lines.size(); ++i) {
    const Polyline& p = lines.lines[i];
    if (p.closed || p.vertices.size() < 2) continue;
    for (const LineVertex* end : {&p.vertices.front(), &p.vertices.back()}) {
      if (!atSeam(end->face)) continue;
      ++out.seamEnds;
      double nearest = 1e300;
      for (std::size_t j = 0; j < lines.lines.size(); ++j) {
        if (j == i) continue;
        for (const LineVertex& v : lines.lines[j].vertices)
          nearest = std::min(nearest, norm(v.position - end->position));
      }
      const double texels = nearest / image.texelSize;
      if (texels <= 1.0) {
        ++out.continued;
        out.worstGapTexels = std::max(out.worstGapTexels, texels);
      }
    }
  }
  return out;
}

void measure(const char* name, const Geometry& g, int resolution) {
  const PreparedLights lights = prepareLights(g, LightRig{});
  const Camera camera = orbitCamera(g.boundingCenter(), 30, 15, framingDistance(g.boundingRadius(), 30.0));
  const GeometryImage& image = g.geometryImage(resolution);
  PelParameters params;
  params.threshold = kDefaultPelThreshold;  // the lines a drawing shows, not every faint fragment
  const LineSet lines = photicExtremumLinesOnGeometryImage(g, image, lights, camera, params);
  const SeamFigures s = seams(g, image, lines);
  // The area next to seams, against which the share of line ends there is
  // judged: ends that seams did not cause fall there in proportion to it.
  const MeshTopology& topo = g.topology();
  double seamArea = 0, area = 0;
  for (std::size_t f = 0; f < g.faceCount(); ++f) {
    bool seam = false;
    for (int e : topo.faceEdges[f])
      for (int o : topo.edgeFaces[std::size_t(e)]) seam = seam || (o >= 0 && image.faceChart[std::size_t(o)] != image.faceChart[f]);
    area += g.faceAreas()[f];
    if (seam) seamArea += g.faceAreas()[f];
  }
  std::size_t ends = 0;
  for (const Polyline& p : lines.lines) ends += p.closed ? 0 : 2;
  std::printf("%s, N = %d, %zu charts: %zu lines, %zu ends; %zu ends at a seam (%.1f %%) where seam faces are %.2f %% "
              "of the area; %zu of them with a line within a texel (worst %.2f texels)\n",
              name, image.resolution, image.charts.size(), lines.lines.size(), ends, s.seamEnds,
              100.0 * double(s.seamEnds) / double(ends), 100.0 * seamArea / area, s.continued, s.worstGapTexels);
  // Ends that seams do not cause fall next to seams in proportion to the
  // area there; the seams' own breaks raise the share. With pieces joined
  // across seams it is 1.6 (bunny) and 1.9 (torus) times the area share,
  // without the join 2.5 and 2.4 (docs/geometry-images.md, "Seams,
  // measured"); the issue's goal, no gap longer than a cell, would be 1.
  EXPECT_GT(lines.lines.size(), 20u) << name;
  EXPECT_LT(double(s.seamEnds) / double(ends), 2.2 * seamArea / area) << name;
}

Polyline line(std::initializer_list<Vec3> points) {
  Polyline p;
  for (const Vec3& x : points) p.vertices.push_back(LineVertex{x, {0, 0, 1}});
  return p;
}

}  // namespace

TEST(GridPelSeams, BunnyAndTorusLinesContinueAcrossChartSeams) {
  const LoadedMesh bunny = loadMesh(std::string(PHOTIC_SOURCE_DIR) + "/assets/meshes/bunny.obj");
  measure("bunny", Geometry(bunny.mesh), 512);
  measure("torus", Geometry(photic::testing::torus(128, 48)), 512);
}

TEST(GridPelSeams, PiecesOfOtherChartsFacingEachOtherAreJoinedClosestFirst) {
  // Two pieces of one line 0.15 apart across a seam (charts 0 and 1), and
  // two more of chart 1 whose ends lie as close but either in the same
  // chart or at a right angle to the first: only the first two join.
  std::vector<Polyline> lines = {line({{0, 0, 0}, {1, 0, 0}}), line({{1.15, 0, 0}, {2, 0, 0}}),
                                 line({{1.1, 0.1, 0}, {1.1, 1, 0}}), line({{1.1, -0.05, 0}, {1.1, -1, 0}})};
  EXPECT_EQ(detail::joinAtSeams(lines, {0, 1, 1, 1}, 0.2), 1u);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0].vertices.size(), 4u);
  EXPECT_NEAR(lines[0].vertices.back().position.x, 2, 1e-12);
  EXPECT_FALSE(lines[0].closed);
  // Out of reach: nothing joins.
  std::vector<Polyline> far = {line({{0, 0, 0}, {1, 0, 0}}), line({{1.3, 0, 0}, {2, 0, 0}})};
  EXPECT_EQ(detail::joinAtSeams(far, {0, 1}, 0.2), 0u);
  EXPECT_EQ(far.size(), 2u);
  // A square's outline in four charts, each piece turning one corner and
  // stopping 0.1 short of the next mid-side: one closed line.
  std::vector<Polyline> loop = {line({{0.55, 0, 0}, {1, 0, 0}, {1, 0.45, 0}}),
                                line({{1, 0.55, 0}, {1, 1, 0}, {0.55, 1, 0}}),
                                line({{0.45, 1, 0}, {0, 1, 0}, {0, 0.55, 0}}),
                                line({{0, 0.45, 0}, {0, 0, 0}, {0.45, 0, 0}})};
  EXPECT_EQ(detail::joinAtSeams(loop, {0, 1, 2, 3}, 0.2), 4u);
  ASSERT_EQ(loop.size(), 1u);
  EXPECT_TRUE(loop[0].closed);
  EXPECT_EQ(loop[0].vertices.size(), 12u);
}
