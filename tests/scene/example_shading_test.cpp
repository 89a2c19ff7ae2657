// Shading learned from an example in the pipeline (scene/example_shading.h,
// issue 11): B′ replaces the shaded render as the underlay, the features
// follow the model's visible lines, the stage is cached by what it reads,
// the scene file keeps shading.example, bad examples are named.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "photic/core/error.h"
#include "photic/output/writers.h"
#include "photic/scene/example_shading.h"
#include "photic/scene/pipeline.h"
#include "photic/scene/scene_io.h"

using namespace photic;
namespace fs = std::filesystem;

namespace {

const std::string kRoot = PHOTIC_SOURCE_DIR;
const std::string kSpot = kRoot + "/assets/meshes/spot.obj";
const std::string kPencil = kRoot + "/assets/styles/hatching-pencil-style.png";
const std::string kSphere = kRoot + "/assets/styles/hatching-sphere-source.png";

Scene exampleScene(int size = 128) {
  Scene scene;
  scene.mesh.path = kSpot;
  scene.output.width = scene.output.height = size;
  scene.camera.view = OrbitView{35, 20, 0};
  scene.shading.enabled = true;
  scene.shading.example.style = kPencil;
  scene.shading.example.source = kSphere;
  return scene;
}

bool isCached(const RenderResult& r, const std::string& stage) {
  return std::find(r.cachedStages.begin(), r.cachedStages.end(), stage) != r.cachedStages.end();
}

double meanGrey(const RasterImage& im) {
  double s = 0;
  for (std::size_t i = 0; i < im.rgba.size(); i += 4) s += im.rgba[i] * im.rgba[i + 3] / 255.0 + 255 - im.rgba[i + 3];
  return s / double(im.rgba.size() / 4);
}

}  // namespace

TEST(ExampleShading, ReplacesTheUnderlayAndIsCachedByWhatItReads) {
  RenderSession session;
  Scene plain = exampleScene();
  plain.shading.example = {};
  const RenderResult lambert = session.render(plain);
  const Scene scene = exampleScene();
  const RenderResult r = session.render(scene);
  ASSERT_TRUE(r.example.has_value());
  EXPECT_EQ(r.example->method, "feature-guided");
  EXPECT_GT(r.example->levels, 0);
  EXPECT_GT(r.example->featurePixels, 0u);
  EXPECT_GT(r.example->coherent + r.example->approximate, 0u);
  ASSERT_TRUE(r.drawing.underlay && lambert.drawing.underlay);
  ASSERT_EQ(r.drawing.underlay->width, 128);
  // B′ is drawn from A′'s pixels where the model is (B's alpha), and is not
  // the Lambert image.
  std::size_t covered = 0;
  for (std::size_t i = 3; i < r.drawing.underlay->rgba.size(); i += 4) {
    ASSERT_EQ(r.drawing.underlay->rgba[i], lambert.drawing.underlay->rgba[i]);
    covered += r.drawing.underlay->rgba[i] == 255;
  }
  EXPECT_GT(covered, 128u * 128u / 10);
  EXPECT_NE(r.drawing.underlay->rgba, lambert.drawing.underlay->rgba);
  std::printf("mean grey: Lambert %.1f, pencil example %.1f\n", meanGrey(*lambert.drawing.underlay),
              meanGrey(*r.drawing.underlay));

  // A line colour edit recomposes; the example is kept.
  Scene recoloured = scene;
  recoloured.lineType(LineType::Contour).visible.color = "#ff0000";
  const RenderResult again = session.render(recoloured);
  EXPECT_TRUE(isCached(again, "example"));
  EXPECT_EQ(again.drawing.underlay->rgba, r.drawing.underlay->rgba);
  // A κ edit makes B′ again.
  Scene kappa = scene;
  kappa.shading.example.kappaFar = 5;
  const RenderResult other = session.render(kappa);
  EXPECT_FALSE(isCached(other, "example"));
  // The same scene in a fresh session: the same bytes (deterministic).
  RenderSession fresh;
  const RenderResult again2 = fresh.render(scene);
  ASSERT_TRUE(again2.drawing.underlay);
  EXPECT_EQ(again2.drawing.underlay->rgba, r.drawing.underlay->rgba);
}

TEST(ExampleShading, EveryMethodAndFeatureSourceDraws) {
  for (ExampleMethod m : {ExampleMethod::FeatureGuided, ExampleMethod::Analogy, ExampleMethod::Quilting})
    for (ExampleFeatures f : {ExampleFeatures::LinesAndEdges, ExampleFeatures::Lines, ExampleFeatures::Edges}) {
      if (m != ExampleMethod::FeatureGuided && f != ExampleFeatures::LinesAndEdges) continue;
      Scene scene = exampleScene(96);
      scene.shading.example.method = m;
      scene.shading.example.features = f;
      scene.shading.example.patch = 16;
      RenderSession session;
      const RenderResult r = session.render(scene);
      ASSERT_TRUE(r.example.has_value()) << toString(m);
      EXPECT_EQ(r.example->method, toString(m));
      ASSERT_TRUE(r.drawing.underlay);
      EXPECT_EQ(r.drawing.underlay->width, 96) << toString(m) << " " << toString(f);
      if (m == ExampleMethod::FeatureGuided) EXPECT_GT(r.example->featurePixels, 0u) << toString(f);
    }
}

// Features from the model's lines: the lines' own pixels are features.
TEST(ExampleShading, FeatureLinesAreTheFramesVisibleLines) {
  RenderSession session;
  Scene scene = exampleScene();
  scene.shading.example = {};
  const RenderResult r = session.render(scene);
  const std::vector<std::vector<Vec2>> lines = visibleFeatureLines(*r.frame);
  std::size_t points = 0, inside = 0;
  for (const auto& l : lines)
    for (const Vec2& p : l) ++points, inside += p.x >= 0 && p.y >= 0 && p.x <= 128 && p.y <= 128;
  EXPECT_GT(points, 50u);
  EXPECT_EQ(inside, points);
  const std::vector<std::vector<Vec2>> half = visibleFeatureLines(*r.frame, 0.5);
  ASSERT_EQ(half.size(), lines.size());
  EXPECT_DOUBLE_EQ(half[0][0].x, lines[0][0].x * 0.5);
}

TEST(ExampleShading, SceneFileKeepsTheExampleWithRelativePaths) {
  const fs::path dir = fs::temp_directory_path() / ("photic-example-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  // The example files next to the scene file: written as bare names.
  fs::create_directories(dir / "styles");
  fs::copy_file(kPencil, dir / "styles" / "pencil.png", fs::copy_options::overwrite_existing);
  fs::copy_file(kSphere, dir / "styles" / "sphere.png", fs::copy_options::overwrite_existing);
  Scene scene = exampleScene();
  scene.shading.example.style = (dir / "styles" / "pencil.png").string();
  scene.shading.example.source = (dir / "styles" / "sphere.png").string();
  scene.shading.example.method = ExampleMethod::Analogy;
  scene.shading.example.kappa = 3.5;
  scene.shading.example.levels = 2;
  saveScene(scene, (dir / "s.json").string());
  const std::string text = [&] {
    std::ifstream in(dir / "s.json");
    return std::string(std::istreambuf_iterator<char>(in), {});
  }();
  EXPECT_NE(text.find("\"method\": \"analogy\""), std::string::npos);
  EXPECT_NE(text.find("\"style\": \"styles/pencil.png\""), std::string::npos) << "relative to the scene file";
  EXPECT_NE(text.find("\"source\": \"styles/sphere.png\""), std::string::npos);
  const Scene back = loadScene((dir / "s.json").string());
  EXPECT_EQ(back.shading.example, scene.shading.example);
  fs::remove_all(dir);
}

TEST(ExampleShading, BadExamplesAreNamed) {
  RenderSession session;
  Scene missing = exampleScene();
  missing.shading.example.style = "/no/such/style.png";
  try {
    session.render(missing);
    FAIL() << "a missing example renders";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/no/such/style.png"), std::string::npos) << e.what();
  }
  Scene mismatched = exampleScene();
  mismatched.shading.example.source = kRoot + "/assets/styles/stylit-sphere-source.png";
  try {
    session.render(mismatched);
    FAIL() << "A and A' of different sizes render";
  } catch (const ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("same size"), std::string::npos) << e.what();
  }
  Scene bad = exampleScene();
  bad.shading.example.neighbourhood = 4;
  EXPECT_THROW(validateScene(bad), ParameterError);
  bad = exampleScene();
  bad.shading.example.kappaNear = 30;
  EXPECT_THROW(validateScene(bad), ParameterError);
  EXPECT_THROW(exampleMethodFromString("patchmatch"), ParameterError);
}
