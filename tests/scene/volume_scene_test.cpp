// Volume scenes (docs/volumes.md, SPEC §1.7): isosurfaces of a sampled field
// drawn through the mesh pipeline, each with its own line types, in one
// working space; their caches per surface; the scene file's volume section.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "photic/core/error.h"
#include "photic/scene/pipeline.h"
#include "photic/scene/scene_io.h"

namespace fs = std::filesystem;
using namespace photic;

namespace {

// v = R − |x − c| on n³ voxels of size h (float32 MetaImage): the level set
// v = a is the sphere of radius R − a about c.
constexpr double kR = 10;
constexpr int kN = 48;
constexpr double kH = 0.5;
const Vec3 kCentre{(kN - 1) * kH / 2 + 3, (kN - 1) * kH / 2 - 2, (kN - 1) * kH / 2 + 1};
const Vec3 kOrigin{3, -2, 1};

class VolumeScene : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("photic-volume-scene-" + std::to_string(std::random_device{}()));
    fs::create_directories(dir_);
    std::vector<float> v(std::size_t(kN) * kN * kN);
    for (int k = 0; k < kN; ++k)
      for (int j = 0; j < kN; ++j)
        for (int i = 0; i < kN; ++i)
          v[std::size_t(i) + std::size_t(kN) * (j + std::size_t(kN) * k)] =
              float(kR - norm(kOrigin + Vec3{i * kH, j * kH, k * kH} - kCentre));
    std::ofstream(dir_ / "sphere.raw", std::ios::binary)
        .write(reinterpret_cast<const char*>(v.data()), std::streamsize(v.size() * sizeof(float)));
    std::ofstream(dir_ / "sphere.mhd") << "ObjectType = Image\nNDims = 3\nDimSize = " << kN << " " << kN << " " << kN
                                       << "\nElementSpacing = " << kH << " " << kH << " " << kH << "\nOffset = "
                                       << kOrigin.x << " " << kOrigin.y << " " << kOrigin.z
                                       << "\nElementType = MET_FLOAT\nElementDataFile = sphere.raw\n";
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }

  // Contours only on an outer sphere of radius 8 and an inner one of radius 4 (the focus).
  Scene nested() const {
    Scene s;
    s.volume.path = (dir_ / "sphere.mhd").string();
    for (double radius : {8.0, 4.0}) {
      SceneSurface& surface = s.volume.surfaces.emplace_back();
      surface.isovalue = kR - radius;
      for (LineTypeSettings& l : surface.lines) l.enabled = false;
      surface.lineType(LineType::Contour).enabled = true;
    }
    s.output.width = s.output.height = 256;
    s.camera.view = OrbitView{30, 20, 0};
    return s;
  }

  fs::path dir_;
};

const LineTypeStats* statsOf(const std::vector<LineTypeStats>& lines, LineType type) {
  for (const auto& s : lines)
    if (s.type == type) return &s;
  return nullptr;
}

}  // namespace

TEST_F(VolumeScene, ContoursOfNestedSpheresLieOnTheirSilhouettesAndTheOuterDoesNotHideTheInner) {
  RenderSession session;
  const RenderResult r = session.render(nested());
  ASSERT_EQ(r.surfaces.size(), 2u);
  for (const SurfaceResult& s : r.surfaces) {
    const LineTypeStats* c = statsOf(s.lines, LineType::Contour);
    ASSERT_NE(c, nullptr) << s.label;
    EXPECT_GT(c->visiblePieces, 0u) << s.label;  // the inner one too: the surfaces are see-through to each other
    EXPECT_EQ(c->hiddenPieces, 0u) << s.label;    // a sphere's silhouette is all in sight
    EXPECT_GT(s.mesh.faces, 1000u) << s.label;
  }
  // The focus frame (the inner sphere): contour points on the sphere of
  // radius 4 about the centre, where the view ray grazes it.
  ASSERT_TRUE(r.frame);
  const Frame& f = *r.frame;
  const Vec3 eye = f.transform.toModel(f.camera.eye);
  double worstRadius = 0, worstGrazing = 0;
  std::size_t points = 0;
  for (const FrameLines& fl : f.lines)
    for (const Polyline& p : fl.lines->lines)
      for (const LineVertex& v : p.vertices) {
        const Vec3 x = f.transform.toModel(v.position);
        worstRadius = std::max(worstRadius, std::abs(norm(x - kCentre) - 4.0));
        worstGrazing = std::max(worstGrazing, std::abs(dot(normalized(x - kCentre), normalized(eye - x))));
        ++points;
      }
  std::printf("%zu contour points: |r - 4| <= %.4f, |n.v| <= %.4f (voxel %.2f)\n", points, worstRadius, worstGrazing,
              kH);
  EXPECT_GT(points, 50u);
  EXPECT_LT(worstRadius, 0.05 * kH * 4);  // far below a voxel: O(h²) placement
  EXPECT_LT(worstGrazing, 0.05);
  // One working space: the frame's transform is the volume's box, not the inner sphere's.
  EXPECT_NEAR(f.transform.center.x, kOrigin.x + (kN - 1) * kH / 2, 1e-9);
  EXPECT_NEAR(1.0 / f.transform.scale, std::sqrt(3.0) * (kN - 1) * kH / 2, 1e-9);
  // Layers named by surface, the outer's first (below).
  ASSERT_GE(r.drawing.layers.size(), 2u);
  EXPECT_EQ(r.drawing.layers.front().name.rfind("iso 2 ", 0), 0u) << r.drawing.layers.front().name;
  EXPECT_EQ(r.drawing.layers.back().name.rfind("iso 6 ", 0), 0u) << r.drawing.layers.back().name;
}

TEST_F(VolumeScene, AnIsovalueEditExtractsOnlyThatSurfaceAgain) {
  RenderSession session;
  Scene s = nested();
  session.render(s);
  const RenderResult same = session.render(s);
  auto cached = [](const RenderResult& r, const std::string& stage) {
    return std::find(r.cachedStages.begin(), r.cachedStages.end(), stage) != r.cachedStages.end();
  };
  EXPECT_TRUE(cached(same, "iso 2: contours"));
  EXPECT_TRUE(cached(same, "iso 6: contours"));
  s.volume.surfaces[1].isovalue = 5;  // the inner sphere grows to radius 5
  const RenderResult edited = session.render(s);
  EXPECT_TRUE(cached(edited, "iso 2: contours"));
  EXPECT_FALSE(cached(edited, "iso 5: contours"));
  EXPECT_EQ(edited.surfaces[1].label, "iso 5");
  EXPECT_GT(edited.surfaces[1].mesh.faces, same.surfaces[1].mesh.faces);  // a larger sphere, more cells
}

TEST_F(VolumeScene, AnIsovalueOutsideTheDataIsAParameterErrorNamingTheSurfaceAndTheRange) {
  RenderSession session;
  Scene s = nested();
  s.volume.surfaces[1].isovalue = 50;
  try {
    session.render(s);
    FAIL() << "no error";
  } catch (const ParameterError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("volume.surfaces[1].isovalue 50"), std::string::npos) << what;
    EXPECT_NE(what.find("sphere.mhd"), std::string::npos) << what;
  }
}

TEST_F(VolumeScene, SceneFileKeepsTheVolumeItsSurfacesAndTheirLineTypes) {
  Scene s = nested();
  s.volume.surfaces[0].name = "skin";
  s.volume.surfaces[0].smoothing = 3;
  s.volume.step = 2;
  s.volume.raw = RawVolumeHeader{{4, 5, 6}, "int16", {1, 2, 3}, true, 16};
  const std::string file = (dir_ / "scene.json").string();
  saveScene(s, file);
  const std::string text = [&] {
    std::ifstream in(file);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }();
  EXPECT_NE(text.find("\"path\": \"sphere.mhd\""), std::string::npos) << text;  // relative to the scene file
  EXPECT_EQ(text.find("\"mesh\""), std::string::npos);  // a volume scene has no mesh file
  Scene back = loadScene(file);
  back.mesh.sceneFile.clear();
  EXPECT_TRUE(back.volume == s.volume);
  EXPECT_FALSE(back.volume.surfaces[1].lineType(LineType::Pel).enabled);
  EXPECT_TRUE(back.volume.surfaces[1].lineType(LineType::Contour).enabled);
}

TEST_F(VolumeScene, ValidationNamesTheVolumeField) {
  auto expectError = [](const Scene& s, const std::string& piece) {
    try {
      validateScene(s);
      ADD_FAILURE() << "no error for " << piece;
    } catch (const ParameterError& e) {
      EXPECT_NE(std::string(e.what()).find(piece), std::string::npos) << e.what();
    }
  };
  Scene s = nested();
  EXPECT_NO_THROW(validateScene(s));
  Scene none = s;
  none.volume.surfaces.clear();
  expectError(none, "volume.surfaces must hold at least one");
  Scene step = s;
  step.volume.step = 0;
  expectError(step, "volume.step");
  Scene smooth = s;
  smooth.volume.surfaces[1].smoothing = -1;
  expectError(smooth, "volume.surfaces[1].smoothing");
  Scene nan = s;
  nan.volume.surfaces[0].isovalue = std::nan("");
  expectError(nan, "volume.surfaces[0].isovalue");
  Scene noMesh;
  noMesh.mesh.path.clear();
  expectError(noMesh, "mesh.path must not be empty");
}
