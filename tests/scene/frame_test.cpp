// The kept frame (scene/frame.h) and the stage caches of RenderSession: what a
// frame holds per visible piece, and that each stage reruns exactly when a
// scene field it reads changes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "photic/output/writers.h"
#include "photic/scene/pipeline.h"

using namespace photic;

namespace {

const std::string kSpot = std::string(PHOTIC_SOURCE_DIR) + "/assets/meshes/spot.obj";

Scene spotScene() {
  Scene scene;
  scene.mesh.path = kSpot;
  scene.output.width = scene.output.height = 320;
  scene.camera.view = OrbitView{35, 20, 0};
  scene.lineType(LineType::Ridge).enabled = true;
  return scene;
}

bool isCached(const RenderResult& r, const std::string& stage) {
  return std::find(r.cachedStages.begin(), r.cachedStages.end(), stage) != r.cachedStages.end();
}

// The point at arc length s along `line` (s taken modulo a loop's length).
Vec3 pointAt(const Polyline& line, double s) {
  const auto& v = line.vertices;
  const std::size_t n = v.size(), segments = line.closed ? n : n - 1;
  const double length = polylineLength(line);
  if (line.closed && length > 0) s = std::fmod(s, length);
  for (std::size_t i = 0; i < segments; ++i) {
    const Vec3 a = v[i].position, b = v[(i + 1) % n].position;
    const double l = norm(b - a);
    if (s <= l || i + 1 == segments) return l > 0 ? a + (b - a) * (std::min(s, l) / l) : a;
    s -= l;
  }
  return v.back().position;
}

void expectOrigins(const Frame& frame, const FrameLines& fl, const std::vector<Polyline>& pieces,
                   const std::vector<PieceSource>& sources, double& checked, std::size_t& pastTheLoopStart) {
  ASSERT_EQ(pieces.size(), sources.size()) << toString(fl.type);
  const double scale = 1e-9;  // working space: the unit sphere
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    const PieceOrigin o = pieceOrigin(pieces[i], sources[i], frame.camera);
    ASSERT_LT(o.source, fl.lines->lines.size());
    const Polyline& source = fl.lines->lines[o.source];
    const auto& v = pieces[i].vertices;
    ASSERT_EQ(o.arcLength.size(), v.size());
    ASSERT_EQ(o.depth.size(), v.size());
    for (std::size_t k = 0; k < v.size(); ++k) {
      // The arc length finds the vertex on its source line...
      EXPECT_LT(norm(pointAt(source, o.arcLength[k]) - v[k].position), 1e-6) << toString(fl.type) << " piece " << i;
      // ... and grows along the piece by the piece's own segment lengths.
      if (k > 0)
        EXPECT_NEAR(o.arcLength[k] - o.arcLength[k - 1], norm(v[k].position - v[k - 1].position), scale);
      EXPECT_NEAR(o.depth[k], norm(v[k].position - frame.camera.eye), scale);
      ++checked;
    }
    if (source.closed && o.arcLength.back() > polylineLength(source)) ++pastTheLoopStart;
  }
}

}  // namespace

TEST(Frame, PiecesKnowTheirSourceArcLengthAndDepth) {
  RenderSession session;
  Scene scene = spotScene();
  scene.output.hiddenLines = true;
  const RenderResult r = session.render(scene);
  ASSERT_TRUE(r.frame);
  double checked = 0;
  std::size_t splitLoops = 0;
  for (const FrameLines& fl : r.frame->lines) {
    expectOrigins(*r.frame, fl, fl.split->visible, fl.split->visibleSource, checked, splitLoops);
    expectOrigins(*r.frame, fl, fl.split->hidden, fl.split->hiddenSource, checked, splitLoops);
  }
  EXPECT_GT(checked, 1000);
  // Pieces of loops that run past the loop's first vertex are covered above.
  EXPECT_GT(splitLoops, 0u);
}

TEST(Frame, ItsDrawingIsTheRenderedDrawing) {
  RenderSession session;
  const Scene scene = spotScene();
  const RenderResult r = session.render(scene);
  EXPECT_EQ(svgDocument(composeDrawing(*r.frame, scene)), svgDocument(r.drawing));
}

TEST(StageCache, AStyleEditOnlyRecomposes) {
  RenderSession session;
  Scene scene = spotScene();
  const RenderResult first = session.render(scene);
  EXPECT_FALSE(isCached(first, "pel"));
  scene.lineType(LineType::Pel).visible.color = "#c03020";
  scene.lineType(LineType::Contour).visible.width = 3;
  scene.lineType(LineType::Ridge).fadeByStrength = true;
  const RenderResult second = session.render(scene);
  for (const char* stage : {"bvh", "lights", "pel", "contours", "boundaries", "ridges", "visibility"})
    EXPECT_TRUE(isCached(second, stage)) << stage;
  // The same drawing a fresh session makes of the edited scene.
  RenderSession fresh;
  EXPECT_EQ(svgDocument(second.drawing), svgDocument(fresh.render(scene).drawing));
  EXPECT_EQ(second.frame->lines[0].lines, first.frame->lines[0].lines);  // shared, not copied
}

TEST(StageCache, EachStageRerunsWhenWhatItReadsChanges) {
  RenderSession session;
  Scene scene = spotScene();
  session.render(scene);

  // A new view: view-dependent types and every visibility test rerun; the
  // ridges (curvature alone) are kept.
  scene.camera.view = OrbitView{80, 10, 0};
  RenderResult r = session.render(scene);
  EXPECT_FALSE(isCached(r, "pel"));
  EXPECT_FALSE(isCached(r, "contours"));
  EXPECT_TRUE(isCached(r, "ridges"));
  EXPECT_TRUE(isCached(r, "boundaries"));
  EXPECT_FALSE(isCached(r, "visibility"));

  // A line parameter: that type alone.
  scene.lineType(LineType::Ridge).trim = 0.2;
  r = session.render(scene);
  EXPECT_FALSE(isCached(r, "ridges"));
  EXPECT_TRUE(isCached(r, "pel"));
  EXPECT_TRUE(isCached(r, "contours"));

  // Lights: the lit types (PELs), not the contours.
  SceneLight light;
  light.type = AuxiliaryLight::Type::Directional;
  light.direction = {1, -1, 0};
  light.region = SphereRegion{{0, 0, 0}, 0.5};
  scene.lights.auxiliary.push_back(light);
  r = session.render(scene);
  EXPECT_FALSE(isCached(r, "lights"));
  EXPECT_FALSE(isCached(r, "pel"));
  EXPECT_TRUE(isCached(r, "contours"));

  // Geometry options, curvature smoothing included: everything built on the geometry.
  scene.geometry.curvatureSmoothing = 1.0;
  r = session.render(scene);
  for (const char* stage : {"lights", "pel", "contours", "ridges", "visibility"})
    EXPECT_FALSE(isCached(r, stage)) << stage;

  // The output size: only the projection and the drawing.
  scene.output.width = 200;
  r = session.render(scene);
  for (const char* stage : {"lights", "pel", "contours", "ridges", "visibility"})
    EXPECT_TRUE(isCached(r, stage)) << stage;
  EXPECT_EQ(r.drawing.width, 200);
  RenderSession fresh;
  EXPECT_EQ(svgDocument(r.drawing), svgDocument(fresh.render(scene).drawing));
}

TEST(StageCache, StrokesAreKeptThroughARestyleAndRerunWhenTheirParametersChange) {
  RenderSession session;
  Scene scene = spotScene();
  scene.output.width = scene.output.height = 384;
  scene.strokes.parameters.enabled = true;
  scene.strokes.parameters.levels = {30, 60};
  const RenderResult first = session.render(scene);
  ASSERT_TRUE(first.strokes);
  EXPECT_FALSE(isCached(first, "strokes"));
  ASSERT_TRUE(first.frame->strokes);
  EXPECT_FALSE(first.frame->strokes->strokes.empty());
  // Opacity, colour by stroke and the shown levels only restyle.
  scene.strokes.parameters.opacity = 0.4;
  scene.strokes.parameters.colorByStroke = true;
  scene.strokes.hiddenLevels = {0};
  const RenderResult second = session.render(scene);
  EXPECT_TRUE(isCached(second, "strokes"));
  EXPECT_EQ(second.frame->strokes, first.frame->strokes);  // the same set, not recomputed
  RenderSession fresh;
  EXPECT_EQ(svgDocument(second.drawing), svgDocument(fresh.render(scene).drawing));
  const std::string svg = svgDocument(second.drawing);
  EXPECT_EQ(svg.find("strokes K=30"), std::string::npos);  // hidden level
  EXPECT_NE(svg.find("strokes K=60"), std::string::npos);
  // A new seed, or a new view, runs the stage again.
  scene.strokes.parameters.seed = 5;
  EXPECT_FALSE(isCached(session.render(scene), "strokes"));
  scene.camera.view = OrbitView{80, 10, 0};
  EXPECT_FALSE(isCached(session.render(scene), "strokes"));
  EXPECT_TRUE(isCached(session.render(scene), "strokes"));
}

TEST(StageCache, ShadingIsKeptUntilItsInputsChange) {
  RenderSession session;
  Scene scene = spotScene();
  scene.shading.enabled = true;
  EXPECT_FALSE(isCached(session.render(scene), "shading"));
  scene.lineType(LineType::Pel).visible.opacity = 0.5;
  EXPECT_TRUE(isCached(session.render(scene), "shading"));
  scene.shading.style = ShadingStyle::Toon;
  EXPECT_FALSE(isCached(session.render(scene), "shading"));
}
