// The style stage in the pipeline (scene/styled.h, issue 10): visible lines
// and strokes drawn as DBSC bodies with exact outlines, media layers, the
// scene file's style section, overrides, the stage caches.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "photic/core/error.h"
#include "photic/dbsc/envelope.h"
#include "photic/output/writers.h"
#include "photic/scene/pipeline.h"
#include "photic/scene/scene_io.h"

using namespace photic;

namespace {

const std::string kSpot = std::string(PHOTIC_SOURCE_DIR) + "/assets/meshes/spot.obj";

Scene styledScene(int size = 320) {
  Scene scene;
  scene.mesh.path = kSpot;
  scene.output.width = scene.output.height = size;
  scene.camera.view = OrbitView{35, 20, 0};
  scene.style.enabled = true;
  return scene;
}

bool isCached(const RenderResult& r, const std::string& stage) {
  return std::find(r.cachedStages.begin(), r.cachedStages.end(), stage) != r.cachedStages.end();
}

const DrawingLayer* layerNamed(const Drawing& d, const std::string& name) {
  for (const DrawingLayer& l : d.layers)
    if (l.name == name) return &l;
  return nullptr;
}

// Shoelace area of contours flattened at 16 points per Bézier, signed.
double contourArea(const std::vector<BezierContour>& contours) {
  double area = 0;
  for (const BezierContour& c : contours)
    for (const CubicBezier& b : c)
      for (int k = 0; k < 16; ++k) {
        auto at = [&](double t) {
          const double u = 1 - t;
          return b.p0 * (u * u * u) + b.p1 * (3 * u * u * t) + b.p2 * (3 * u * t * t) + b.p3 * (t * t * t);
        };
        const Vec2 p = at(k / 16.0), q = at((k + 1) / 16.0);
        area += 0.5 * (p.x * q.y - q.x * p.y);
      }
  return area;
}

}  // namespace

TEST(Style, VisibleLinesBecomeClosedFilledOutlinesOfTheirBodies) {
  RenderSession session;
  const RenderResult r = session.render(styledScene());
  ASSERT_TRUE(r.style);
  ASSERT_TRUE(r.frame->styled);
  const DrawingLayer* pel = layerNamed(r.drawing, "pel");
  ASSERT_NE(pel, nullptr);
  EXPECT_TRUE(pel->polylines.empty());  // replaced by the bodies
  ASSERT_FALSE(pel->shapes.empty());
  std::size_t shapes = 0;
  for (const DrawingLayer& l : r.drawing.layers) shapes += l.shapes.size();
  EXPECT_EQ(shapes, r.style->bodies);
  EXPECT_GE(r.style->controlDisks, 2 * r.style->bodies);
  for (const FilledShape& s : pel->shapes) {
    ASSERT_FALSE(s.contours.empty());
    for (const BezierContour& c : s.contours) {
      ASSERT_FALSE(c.empty());
      EXPECT_EQ(c.back().p3.x, c.front().p0.x);
      EXPECT_EQ(c.back().p3.y, c.front().p0.y);
    }
  }
  // Every body's outline lies on its own DBSC: a contour's start is an
  // envelope or cap point, at distance r(t) from the centre at some t.
  const StyledLayer& styled = r.frame->styled->layers.front();
  for (const StyledStroke& s : styled.strokes) {
    const Vec2 p = s.outline.front().front().p0;
    double best = 1e300;
    const double a = startParameter(s.curve), b = endParameter(s.curve);
    for (int k = 0; k <= 400; ++k) {
      const DiskPoint d = evaluate(s.curve, a + (b - a) * k / 400.0);
      best = std::min(best, std::abs(norm(p - d.centre) - d.radius));
    }
    EXPECT_LT(best, 0.3);
  }
}

TEST(Style, OutlinesScaleWithTheOutputSize) {
  // The bodies are sized at 1024 px and scale with the width: the same view
  // at twice the size has four times the inked area (within the tolerance's
  // and the fit's share).
  auto inkedArea = [](int size) {
    RenderSession session;
    Scene scene = styledScene(size);
    scene.style.thickness.constant.width = 6;
    const RenderResult r = session.render(scene);
    double area = 0;
    for (const DrawingLayer& l : r.drawing.layers)
      for (const FilledShape& s : l.shapes) area += std::abs(contourArea(s.contours));
    return area;
  };
  const double small = inkedArea(256), large = inkedArea(512);
  ASSERT_GT(small, 0);
  EXPECT_NEAR(large / small, 4.0, 0.4);
}

TEST(Style, ColourEditsOnlyRecomposeAnInkDrawing) {
  RenderSession session;
  Scene scene = styledScene();
  const RenderResult first = session.render(scene);
  EXPECT_FALSE(isCached(first, "style"));
  scene.lineType(LineType::Pel).visible.color = "#aa0000";
  scene.lineType(LineType::Pel).visible.opacity = 0.5;
  const RenderResult second = session.render(scene);
  EXPECT_TRUE(isCached(second, "style"));
  EXPECT_EQ(second.frame->styled, first.frame->styled);
  const DrawingLayer* pel = layerNamed(second.drawing, "pel");
  ASSERT_NE(pel, nullptr);
  EXPECT_EQ(pel->style.color, "#aa0000");
  scene.style.thickness.constant.width = 4;
  EXPECT_FALSE(isCached(session.render(scene), "style"));
}

TEST(Style, AMediumDrawsItsLayersOnPaperAndTheSameSeedGivesTheSameBytes) {
  Scene scene = styledScene(256);
  scene.style.medium = Medium::Pencil;
  scene.style.grade = PencilGrade::B6;
  RenderSession session;
  const RenderResult r = session.render(scene);
  const DrawingLayer* pel = layerNamed(r.drawing, "pel");
  ASSERT_NE(pel, nullptr);
  ASSERT_TRUE(pel->media);
  EXPECT_EQ(pel->media->width, 256);
  ASSERT_TRUE(r.drawing.paper);
  EXPECT_GT(r.style->mediaStrokes, 0u);
  const auto png = encodePng(rasterize(r.drawing, Background::White));
  RenderSession again;
  EXPECT_EQ(encodePng(rasterize(again.render(scene).drawing, Background::White)), png);
  // Another grade re-renders the media, not the bodies.
  scene.style.grade = PencilGrade::H2;
  const RenderResult hard = session.render(scene);
  EXPECT_TRUE(isCached(hard, "style"));
  EXPECT_FALSE(isCached(hard, "media"));
  EXPECT_NE(encodePng(rasterize(hard.drawing, Background::White)), png);
}

TEST(Style, OverridesSetTheMediumPerLineType) {
  Scene scene = styledScene(256);
  scene.lineType(LineType::Contour).enabled = true;
  StyleOverride o;
  o.type = LineType::Contour;
  o.medium = Medium::Charcoal;
  o.widthFactor = 2;
  scene.style.overrides.push_back(o);
  RenderSession session;
  const RenderResult r = session.render(scene);
  const DrawingLayer* contours = layerNamed(r.drawing, toString(LineType::Contour));
  const DrawingLayer* pel = layerNamed(r.drawing, "pel");
  ASSERT_NE(contours, nullptr);
  ASSERT_NE(pel, nullptr);
  EXPECT_TRUE(contours->media);
  EXPECT_FALSE(pel->media);  // still ink: vector fills in every format
  EXPECT_EQ(strokeLook(scene.style, LineType::Contour, -1).widthFactor, 2);
  EXPECT_EQ(strokeLook(scene.style, LineType::Pel, -1).medium, Medium::Ink);
}

TEST(Style, StrokesBecomeBodiesInTheirLevelLayers) {
  Scene scene = styledScene(256);
  scene.strokes.parameters.enabled = true;
  scene.strokes.parameters.levels = {40};
  RenderSession session;
  const RenderResult r = session.render(scene);
  ASSERT_TRUE(r.frame->strokes);
  const DrawingLayer* level = nullptr;
  for (const DrawingLayer& l : r.drawing.layers)
    if (l.name.rfind("strokes", 0) == 0) level = &l;
  ASSERT_NE(level, nullptr);
  EXPECT_TRUE(level->polylines.empty());
  EXPECT_FALSE(level->shapes.empty());
}

TEST(Style, TheSceneFileKeepsEveryStyleField) {
  Scene scene = styledScene();
  SceneStyle& s = scene.style;
  s.medium = Medium::WetBrush;
  s.grade = PencilGrade::B4;
  s.pressure = 0.6;
  s.tolerance = 0.5;
  s.jitter = 1.5;
  s.seed = 9;
  s.mediaInSvg = true;
  s.paper.kind = "rough";
  s.paper.visible = false;
  s.paper.seed = 3;
  s.thickness.depth.enabled = true;
  s.thickness.depth.minFactor = 0.3;
  s.thickness.taper.shape = TaperShape::Power;
  s.thickness.alongStroke.enabled = true;
  s.thickness.alongStroke.curve = {{0, 0.5}, {0.5, 2}, {1, 0.5}};
  s.thickness.calligraphy.penAngle = 30;
  s.modifiers.dash.enabled = true;
  s.modifiers.dash.pattern = {{10, 3}, {2, 3}};
  s.modifiers.cap = CapStyle::Square;
  s.modifiers.smooth.enabled = true;
  s.modifiers.smooth.iterations = 7;
  StyleOverride o;
  o.type = LineType::Contour;
  o.level = 1;
  o.color = "#123456";
  o.opacity = 0.5;
  o.grade = PencilGrade::H4;
  scene.style.overrides = {o, StyleOverride{}};
  const Scene back = fromJson(toJson(scene, ""), "scene.json", "");
  EXPECT_EQ(back.style, scene.style);
}

TEST(Style, BadStyleValuesInTheSceneFileNameTheField) {
  auto problem = [](const std::string& style) {
    const std::string text = R"({"photic_scene": 1, "mesh": {"path": "m.obj"}, "style": )" + style + "}";
    try {
      fromJson(text, "bad.json", "");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(problem(R"({"medium": "crayon"})").find("style.medium"), std::string::npos);
  EXPECT_NE(problem(R"({"grade": "10B"})").find("style.grade"), std::string::npos);
  EXPECT_NE(problem(R"({"tolerance": -1})").find("style.tolerance"), std::string::npos);
  EXPECT_NE(problem(R"({"thickness": {"taper": {"start_length": -2}}})").find("taper"), std::string::npos);
  EXPECT_NE(problem(R"({"paper": {"kind": "papyrus"}})").find("style.paper.kind"), std::string::npos);
  EXPECT_NE(problem(R"({"overrides": [{"color": "red"}]})").find("style.overrides[0].color"), std::string::npos);
  EXPECT_NE(problem(R"({"modifiers": {"dash": {"pattern": [[1]]}}})").find("pattern[0]"), std::string::npos);
  EXPECT_NE(problem(R"({"colour": "#000000"})").find("style.colour"), std::string::npos);
  for (const std::string& p : {problem(R"({"medium": "crayon"})"), problem(R"({"tolerance": -1})")}) {
    EXPECT_EQ(p.find('\n'), std::string::npos);
    EXPECT_EQ(p.rfind("bad.json", 0), 0u) << p;
  }
}
