// Picking and brush selection in a view (scene/picking.h).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "photic/core/error.h"
#include "photic/scene/picking.h"
#include "support/analytic_meshes.h"

namespace fs = std::filesystem;
using namespace photic;

namespace {
class PickingTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("photic-picking-" + std::to_string(std::random_device{}()));
    fs::create_directories(dir_);
    const std::string path = (dir_ / "sphere.obj").string();
    std::ofstream out(path);
    out.precision(17);
    const TriMesh m = photic::testing::icosphere(4);
    for (const Vec3& p : m.positions) out << "v " << p.x << " " << p.y << " " << p.z << "\n";
    for (const auto& f : m.faces) out << "f " << f[0] + 1 << " " << f[1] + 1 << " " << f[2] + 1 << "\n";
    out.close();
    scene_.mesh.path = path;
    scene_.camera.view = OrbitView{0, 0, 4};  // looking from +Z
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  fs::path dir_;
  Scene scene_;
  RenderSession session_;
  const Viewport view_{400, 300};
};
}  // namespace

TEST_F(PickingTest, CentrePixelHitsTheNearSideOfTheSphere) {
  const auto hit = pickSurface(session_, scene_, view_, {200, 150});
  ASSERT_TRUE(hit.has_value());
  const auto& m = session_.geometry().mesh();
  const auto& f = m.faces[std::size_t(hit->face)];
  const Vec3 b = hit->barycentric;
  const Vec3 p = b.x * m.positions[f[0]] + b.y * m.positions[f[1]] + b.z * m.positions[f[2]];
  EXPECT_GT(p.z, 0.99);  // the point facing the camera, not the back
  EXPECT_NEAR(p.x, 0, 0.02);
  EXPECT_NEAR(b.x + b.y + b.z, 1, 1e-6);
  EXPECT_FALSE(pickSurface(session_, scene_, view_, {2, 2}).has_value());  // the corner misses the sphere
}

TEST_F(PickingTest, BrushPaintsOnlyVisibleVerticesInsideItsDisc) {
  const double radius = 30;
  const auto region = brushVertices(session_, scene_, view_, {200, 150}, radius);
  ASSERT_GT(region.size(), 10u);
  const Camera camera = resolveCamera(scene_.camera, session_.mesh().transform);
  const Projector projector(camera, view_.width, view_.height);
  const auto& P = session_.geometry().mesh().positions;
  std::size_t expected = 0;
  for (std::size_t v = 0; v < P.size(); ++v) {
    const Vec2 q = projector.toPixel(P[v]);
    if (P[v].z > 0 && std::hypot(q.x - 200, q.y - 150) <= radius) ++expected;
  }
  EXPECT_EQ(region.size(), expected);
  for (int v : region) EXPECT_GT(P[v].z, 0) << v;  // never the hidden back side
  const Vec2 c = regionCentroidPixel(session_, scene_, view_, region);
  EXPECT_NEAR(c.x, 200, 2);
  EXPECT_NEAR(c.y, 150, 2);
  EXPECT_TRUE(brushVertices(session_, scene_, view_, {5, 5}, 3).empty());
  EXPECT_THROW(brushVertices(session_, scene_, {0, 10}, {5, 5}, 3), ParameterError);
  EXPECT_THROW(regionCentroidPixel(session_, scene_, view_, {}), ParameterError);
}
