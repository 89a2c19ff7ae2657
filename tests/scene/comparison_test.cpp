// The comparison sheet over a sphere: one panel per requested line type, the
// shaded panel fills exactly the disc, the contour panel draws the predicted
// silhouette circle, failures stay inside their panel.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <set>
#include <string>

#include "photic/core/error.h"
#include "photic/scene/comparison.h"
#include "support/analytic_meshes.h"
#include "support/temp_dir.h"

using namespace photic;
using ::testing::HasSubstr;
using ::testing::StartsWith;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kW = 160, kH = 128;  // not square, so a swapped width and height shows

using Colour = std::array<std::uint8_t, 4>;

Colour at(const RasterImage& img, int x, int y) {
  const std::size_t i = (static_cast<std::size_t>(y) * img.width + x) * 4;
  return {img.rgba[i], img.rgba[i + 1], img.rgba[i + 2], img.rgba[i + 3]};
}

bool white(Colour c) { return c[0] == 255 && c[1] == 255 && c[2] == 255; }

class ComparisonTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // A sphere off the origin in model units: the sheet must go through the
    // scene's model → working space conversion like any render.
    path_ = (dir_.path / "sphere.obj").string();
    std::ofstream out(path_);
    out.precision(17);
    const TriMesh m = photic::testing::icosphere(3, 4.0, {1, 2, -3});
    for (const Vec3& p : m.positions) out << "v " << p.x << " " << p.y << " " << p.z << "\n";
    for (const auto& f : m.faces) out << "f " << f[0] + 1 << " " << f[1] + 1 << " " << f[2] + 1 << "\n";
    out.close();
    scene_.mesh.path = path_;
    options_.panelWidth = kW;
    options_.panelHeight = kH;
  }

  // The silhouette predicted for the sphere: centre and radius in pixels.
  // A sphere of radius ρ seen from distance d touches its cone of sight
  // along the circle at ρ²/d toward the eye, of radius ρ √(1 − ρ²/d²).
  struct Circle {
    Vec2 centre;
    double radius = 0;
  };
  Circle silhouette(RenderSession& session) {
    session.prepare(scene_);
    double rho = 0;
    for (const Vec3& p : session.mesh().mesh.positions) rho = std::max(rho, norm(p));
    const Camera camera = resolveCamera(scene_.camera, session.mesh().transform);
    const Projector projector(camera, kW, kH);
    const Vec3 toEye = camera.eye - camera.target;
    const double d = norm(toEye);
    const Vec3 axis = toEye / d;
    const Vec3 side = normalized(cross(axis, camera.up));
    const Vec3 rim = axis * (rho * rho / d) + side * (rho * std::sqrt(1 - rho * rho / (d * d)));
    Circle c;
    c.centre = projector.toPixel(Vec3{0, 0, 0});
    c.radius = norm(projector.toPixel(rim) - c.centre);
    return c;
  }

  static double distance(const Circle& c, int x, int y) {
    return norm(Vec2{x + 0.5, y + 0.5} - c.centre);
  }

  photic::testing::TempDir dir_{"photic-comparison-test"};
  std::string path_;
  Scene scene_;
  ComparisonSheetOptions options_;
};

const SheetPanel& panelNamed(const std::vector<SheetPanel>& panels, const std::string& label) {
  for (const SheetPanel& p : panels)
    if (p.label == label) return p;
  throw std::runtime_error("no panel " + label);
}

}  // namespace

TEST(ComparisonLineTypes, EveryAvailableTypeButMeshContoursOnce) {
  const std::vector<LineType> types = comparisonLineTypes();
  ASSERT_FALSE(types.empty());
  EXPECT_EQ(types[0], LineType::Pel);
  EXPECT_EQ(types[1], LineType::Contour);
  EXPECT_EQ(std::set<LineType>(types.begin(), types.end()).size(), types.size());
  for (LineType t : sceneLineTypes()) {
    const bool listed = std::find(types.begin(), types.end(), t) != types.end();
    EXPECT_EQ(listed, t != LineType::MeshContour) << toString(t);
  }
  std::set<std::string> labels;
  for (LineType t : types) labels.insert(comparisonLabel(t));
  EXPECT_EQ(labels.size(), types.size());  // every panel tells which type it is
  EXPECT_EQ(comparisonLabel(LineType::SuggestiveContour), "suggestive contours");
}

TEST_F(ComparisonTest, OnePanelPerRequestedTypeAfterTheShadedOne) {
  options_.lineTypes = {LineType::Ridge, LineType::Pel, LineType::Contour};
  RenderSession session;
  const std::vector<SheetPanel> panels = renderComparisonPanels(session, scene_, options_);
  ASSERT_EQ(panels.size(), 4u);
  EXPECT_EQ(panels[0].label, "shaded (lambert)");
  EXPECT_EQ(panels[1].label, "ridges");
  EXPECT_EQ(panels[2].label, "PEL");
  EXPECT_EQ(panels[3].label, "contours");
  for (const SheetPanel& p : panels) {
    EXPECT_EQ(p.image.width, kW) << p.label;
    EXPECT_EQ(p.image.height, kH) << p.label;
  }
  EXPECT_TRUE(panels[3].note.empty()) << panels[3].note;
}

TEST_F(ComparisonTest, DefaultSheetHasEveryComparisonType) {
  RenderSession session;
  const std::vector<SheetPanel> panels = renderComparisonPanels(session, scene_, options_);
  const std::vector<LineType> types = comparisonLineTypes();
  ASSERT_EQ(panels.size(), types.size() + 1);
  for (std::size_t i = 0; i < types.size(); ++i) {
    EXPECT_EQ(panels[i + 1].label, comparisonLabel(types[i]));
    EXPECT_THAT(panels[i + 1].note, ::testing::Not(StartsWith("failed"))) << panels[i + 1].label;
  }
}

TEST_F(ComparisonTest, ShadedPanelUsesTheSceneStyleAndFillsTheDiscOnly) {
  // Gooch never reaches white, so every pixel of the disc must differ from
  // the white background (Lambert is white at the headlight's highlight).
  scene_.shading.style = ShadingStyle::Gooch;
  options_.lineTypes = {LineType::Contour};
  RenderSession session;
  const Circle c = silhouette(session);
  ASSERT_GT(c.radius, 30);
  const std::vector<SheetPanel> panels = renderComparisonPanels(session, scene_, options_);
  const SheetPanel& shaded = panels.at(0);
  EXPECT_EQ(shaded.label, "shaded (gooch)");
  int inside = 0, outside = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const double r = distance(c, x, y);
      if (r < c.radius - 1.5) {
        ++inside;
        EXPECT_FALSE(white(at(shaded.image, x, y))) << x << "," << y;
      } else if (r > c.radius + 1.5) {
        ++outside;
        EXPECT_TRUE(white(at(shaded.image, x, y))) << x << "," << y;
      }
    }
  EXPECT_GT(inside, 1000);
  EXPECT_GT(outside, 1000);
}

TEST_F(ComparisonTest, ContourPanelInksThePredictedSilhouetteInTheSceneColour) {
  scene_.lineType(LineType::Contour).visible.color = "#c00000";
  options_.lineTypes = {LineType::Contour};
  RenderSession session;
  const Circle c = silhouette(session);
  const std::vector<SheetPanel> panels = renderComparisonPanels(session, scene_, options_);
  const SheetPanel& contours = panels.at(1);
  ASSERT_EQ(contours.label, "contours");
  // Ink: clearly red, far from both the white background and the faint
  // grey backdrop (which keeps r = g = b).
  constexpr int kSectors = 90;
  std::vector<int> perSector(kSectors, 0);
  int ink = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const Colour p = at(contours.image, x, y);
      if (!(p[0] > 150 && p[1] < 120 && p[2] < 120)) continue;
      ++ink;
      const double r = distance(c, x, y);
      EXPECT_NEAR(r, c.radius, 2.5) << "ink at " << x << "," << y;
      const double angle = std::atan2(y + 0.5 - c.centre.y, x + 0.5 - c.centre.x);
      ++perSector[static_cast<int>((angle + kPi) / (2 * kPi) * kSectors) % kSectors];
    }
  EXPECT_GT(ink, 2 * c.radius);  // at least a pixel-wide line all around
  const int covered = static_cast<int>(std::count_if(perSector.begin(), perSector.end(), [](int n) { return n > 0; }));
  EXPECT_GE(covered, kSectors - 2);
}

TEST_F(ComparisonTest, LinePanelsShowAFaintBackdropOrWhite) {
  options_.lineTypes = {LineType::Contour};
  RenderSession session;
  const Circle c = silhouette(session);
  // A point at 0.8 of the radius: Lambert n·l ≈ 0.6 there, a mid grey.
  const int x = static_cast<int>(c.centre.x + 0.8 * c.radius), y = static_cast<int>(c.centre.y);
  const int xOut = static_cast<int>(c.centre.x + c.radius + 8);
  const std::vector<SheetPanel> faint = renderComparisonPanels(session, scene_, options_);
  const Colour shaded = at(faint[0].image, x, y), backdrop = at(faint[1].image, x, y);
  ASSERT_LT(shaded[0], 200);
  EXPECT_LT(backdrop[0], 255);
  EXPECT_GT(backdrop[0], 255 - (255 - shaded[0]) / 2);  // much lighter than the shaded panel
  EXPECT_TRUE(white(at(faint[1].image, xOut, y)));

  options_.backdropStrength = 0;
  const std::vector<SheetPanel> plain = renderComparisonPanels(session, scene_, options_);
  EXPECT_TRUE(white(at(plain[1].image, x, y)));
}

TEST_F(ComparisonTest, AFailingTypeNotesItsPanelAndTheSheetStillRenders) {
  // A crease angle outside (0, 180) is refused by the crease extractor when
  // the panel is drawn (validateScene only checks that the trim is finite).
  scene_.lineType(LineType::Crease).trim = 200;
  options_.lineTypes = {LineType::Crease, LineType::Contour, LineType::Boundary};
  RenderSession session;
  const std::vector<SheetPanel> panels = renderComparisonPanels(session, scene_, options_);
  ASSERT_EQ(panels.size(), 4u);
  const SheetPanel& creases = panelNamed(panels, "creases");
  EXPECT_THAT(creases.note, StartsWith("failed: "));
  EXPECT_THAT(creases.note, HasSubstr("crease angle"));
  EXPECT_TRUE(std::all_of(creases.image.rgba.begin(), creases.image.rgba.end(), [](auto v) { return v == 255; }));
  EXPECT_TRUE(panelNamed(panels, "contours").note.empty());
  // A closed sphere has no boundary: the panel says so instead of being blank.
  EXPECT_EQ(panelNamed(panels, "boundaries").note, "no lines in this view");
}

TEST_F(ComparisonTest, SheetIsTheComposedGridOfThePanels) {
  options_.lineTypes = {LineType::Pel, LineType::Contour, LineType::Ridge};
  options_.columns = 2;
  RenderSession session;
  const RasterImage sheet = renderComparisonSheet(session, scene_, options_);
  // Default style: margin 16, gutter 12, labels 12 px in 24 px strips.
  EXPECT_EQ(sheet.width, 2 * 16 + 2 * kW + 12);
  EXPECT_EQ(sheet.height, 2 * 16 + 2 * (kH + 24) + 12);
  const RasterImage again = composeSheet(renderComparisonPanels(session, scene_, options_), 2, options_.style);
  EXPECT_EQ(sheet.rgba, again.rgba);  // deterministic, and exactly the composed panels
}

TEST_F(ComparisonTest, BadOptionsAndMissingMeshesAreErrors) {
  RenderSession session;
  ComparisonSheetOptions o = options_;
  o.panelWidth = 0;
  EXPECT_THROW(renderComparisonSheet(session, scene_, o), ParameterError);
  o = options_;
  o.columns = -2;
  EXPECT_THROW(renderComparisonSheet(session, scene_, o), ParameterError);
  o = options_;
  o.lineTypes = {LineType::Contour, LineType::Pel, LineType::Contour};
  try {
    renderComparisonSheet(session, scene_, o);
    ADD_FAILURE() << "a type asked for twice was accepted";
  } catch (const ParameterError& e) {
    EXPECT_THAT(e.what(), HasSubstr("contours"));
  }
  Scene missing = scene_;
  missing.mesh.path = (dir_.path / "nothing.obj").string();
  EXPECT_THROW(renderComparisonSheet(session, missing, options_), InputError);
}
