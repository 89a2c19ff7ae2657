// Agreement with rtsc 1.6's own drawings (tests/data/rtsc-reference, its
// README gives the camera, visibility and line rendering). Photic renders the
// same mesh through the same camera at 1024², lines 2 px wide like rtsc's
// discs, with every threshold set to rtsc's value (docs/rtsc-agreement.md), and the evaluation module (photic-compare's code)
// measures the share of line pixels within 2 px both ways.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "photic/evaluation/compare.h"
#include "photic/geometry/Geometry.h"
#include "photic/lighting/illumination.h"
#include "photic/lines/extract.h"
#include "photic/output/writers.h"
#include "photic/scene/Scene.h"
#include "photic/scene/pipeline.h"
#include "rtsc_zbuffer.h"
#include "shortfalls.h"

namespace photic {
namespace {

const std::string kReferences = std::string(PHOTIC_SOURCE_DIR) + "/tests/data/rtsc-reference/";

struct Model {
  const char* name;
  const char* mesh;  // relative to the source tree
};
constexpr Model kModels[] = {
    {"spot", "assets/meshes/spot.obj"},
    {"teapot", "assets/meshes/teapot.obj"},
    {"fandisk", "assets/meshes/fandisk.obj"},
    {"elephant", "tests/data/meshes/cgal/elephant.off"},
    {"femur", "tests/data/meshes/cgal/femur.off"},
    {"hand", "tests/data/meshes/cgal/hand.off"},
    {"knot1", "tests/data/meshes/cgal/knot1.off"},
    {"mushroom", "tests/data/meshes/cgal/mushroom.off"},
};

struct Drawn {
  const char* reference;  // file stem after "<model>_"
  std::vector<LineType> types;
};
const std::vector<Drawn> kDrawn = {
    {"contours", {LineType::Contour}},
    {"suggestive_contours", {LineType::SuggestiveContour}},
    {"ridges_valleys", {LineType::Ridge, LineType::Valley}},
    {"apparent_ridges", {LineType::ApparentRidge}},
};


nlohmann::json cameraJson(const Model& model) {
  std::ifstream in(kReferences + model.name + "_camera.json");
  return nlohmann::json::parse(in);
}

Scene referenceScene(const Model& model) {
  const nlohmann::json camera = cameraJson(model);
  auto vec = [&](const char* key) {
    const auto& a = camera.at(key);
    return Vec3{a[0].get<double>(), a[1].get<double>(), a[2].get<double>()};
  };
  Scene scene;
  scene.mesh.path = std::string(PHOTIC_SOURCE_DIR) + "/" + model.mesh;
  // trimesh2 keeps every vertex the file lists: the teapot's patches share
  // positions, not vertices, so rtsc sees their seams as boundaries. The
  // same mesh for both (a no-op on the other seven models).
  scene.mesh.weldVertices = false;
  scene.camera.view = LookAtView{vec("eye"), vec("target"), vec("up")};
  scene.camera.projection = Camera::Projection::Perspective;
  scene.camera.fovYDegrees = camera.at("vertical_fov_deg").get<double>();
  scene.output.width = camera.at("image_width").get<int>();
  scene.output.height = camera.at("image_height").get<int>();
  for (LineType t : sceneLineTypes()) scene.lineType(t).enabled = false;
  return scene;
}

// rtsc's defaults (its README: sug_thresh, rv_thresh, ar_thresh), which are
// Photic's trims one for one, here with the very feature size rtsc used: its
// estimate from 500 random vertices differs from Photic's all-vertex value by
// up to 16 %, and the trims scale with h (ridges, valleys) or h² (the others).
// `ratio` = Photic's feature size / rtsc's.
// PHOTIC_RTSC_HSCALE=s builds the trims from s times rtsc's feature size, to
// see which figures lie within a trim's reach (docs/rtsc-agreement.md).
double rtscTrim(LineType type, double ratio) {
  switch (type) {
    case LineType::SuggestiveContour: return 0.01 * ratio * ratio;
    case LineType::Ridge:
    case LineType::Valley: return 0.1 * ratio;
    case LineType::ApparentRidge: return 0.1 * ratio * ratio;
    default: return 0;
  }
}

// Photic's feature size (rtsc's definition, from Photic's curvatures) over the
// value rtsc used (times PHOTIC_RTSC_HSCALE when set).
double featureSizeRatio(const Model& model, const RenderSession& session) {
  const double rtscSize = cameraJson(model).at("rtsc_settings").at("feature_size").get<double>();
  const double photicSize = session.mesh().transform.lengthToModel(session.geometry().featureSize());
  std::printf("%-9s feature size: photic %.6g, rtsc %.6g (ratio %.3f)\n", model.name, photicSize, rtscSize,
              photicSize / rtscSize);
  const char* hs = std::getenv("PHOTIC_RTSC_HSCALE");
  return photicSize / rtscSize / (hs ? std::atof(hs) : 1.0);
}

// One session per model for all tests: the mesh, its geometry and its BVH
// are built once.
RenderSession& sessionFor(const Model& model) {
  static std::map<std::string, std::unique_ptr<RenderSession>> sessions;
  auto& s = sessions[model.name];
  if (!s) s = std::make_unique<RenderSession>();
  return *s;
}

struct Agreement {
  double precision = -1, recall = -1;  // % within 2 px: Photic → rtsc, rtsc → Photic
  std::size_t photicPixels = 0, rtscPixels = 0;
};

// For looking at a disagreement: rtsc's line pixels blue, Photic's red, both
// black, in DIR/<reference name>, when PHOTIC_RTSC_OVERLAYS=DIR is set.
void writeOverlay(const RasterImage& photic, const RasterImage& rtsc, const std::string& dir,
                  const std::string& referencePng) {
  const LineMask p = lineMask(photic), r = lineMask(rtsc);
  RasterImage out{p.width, p.height, std::vector<std::uint8_t>(4 * p.line.size(), 255)};
  for (std::size_t i = 0; i < p.line.size(); ++i) {
    if (p.line[i]) out.rgba[4 * i + 1] = out.rgba[4 * i + 2] = 0;
    if (r.line[i]) out.rgba[4 * i] = out.rgba[4 * i + 1] = 0;
  }
  writePng(out, dir + "/" + std::filesystem::path(referencePng).filename().string());
}

// `types` of `scene` (their settings as given) drawn black, 2 px wide, as rtsc draws.
RasterImage renderTypes(RenderSession& session, Scene scene, const std::vector<LineType>& types) {
  for (LineType t : types) {
    LineTypeSettings& s = scene.lineType(t);
    s.enabled = true;
    s.fadeByStrength = false;
    s.visible.color = "#000000";
    s.visible.width = 2.0;
    s.visible.opacity = 1.0;
  }
  return rasterize(session.render(scene).drawing, Background::White);
}

// Renders `types` of `scene` and compares with the reference drawing.
Agreement compareWith(RenderSession& session, Scene scene, const std::vector<LineType>& types,
                      const std::string& referencePng) {
  const RasterImage photic = renderTypes(session, scene, types);
  const RasterImage rtsc = readPng(referencePng);
  const Comparison c = compareDrawings(photic, "photic", rtsc, referencePng);
  if (const char* dir = std::getenv("PHOTIC_RTSC_OVERLAYS")) writeOverlay(photic, rtsc, dir, referencePng);
  Agreement a;
  a.photicPixels = c.aToB.linePixels;
  a.rtscPixels = c.bToA.linePixels;
  constexpr int k2px = 2;  // kWithinRadii[2] == 2
  static_assert(kWithinRadii[k2px] == 2);
  if (c.aToB.within[k2px]) a.precision = *c.aToB.within[k2px];
  if (c.bToA.within[k2px]) a.recall = *c.bToA.within[k2px];
  return a;
}

void print(const char* model, const char* type, const Agreement& a) {
  std::printf("%-9s %-20s photic %6zu px  rtsc %6zu px  photic->rtsc %6.1f %%  rtsc->photic %6.1f %%\n", model, type,
              a.photicPixels, a.rtscPixels, a.precision, a.recall);
}

void expectBound(const testing::Shortfall& bound, const Agreement& a) {
  EXPECT_GE(a.precision, bound.precision) << bound.model << " " << bound.reference << ": Photic's pixels near rtsc's";
  EXPECT_GE(a.recall, bound.recall) << bound.model << " " << bound.reference << ": rtsc's pixels near Photic's";
}

TEST(RtscReference, PlainDrawingsAgreeAtRtscThresholds) {
  for (const Model& model : kModels) {
    RenderSession& session = sessionFor(model);
    Scene scene = referenceScene(model);
    session.prepare(scene);
    const double ratio = featureSizeRatio(model, session);
    // rtsc's value is an estimate from 500 random vertices (fandisk's is the
    // cap, of a slightly different bounding sphere): within 20 % of Photic's.
    EXPECT_NEAR(ratio, 1.0, 0.2) << model.name << ": rtsc's feature size";
    // rtsc's contours are the zero crossings of n·v alone: no contours on creases.
    scene.lineType(LineType::Contour).onCreases = false;
    for (const Drawn& d : kDrawn) {
      for (LineType t : d.types) {
        scene.lineType(t).threshold = {StrengthThreshold::Mode::Absolute, 0.0};
        scene.lineType(t).trim = rtscTrim(t, ratio);
      }
      const std::string png = kReferences + model.name + "_" + d.reference + ".png";
      const Agreement a = compareWith(session, scene, d.types, png);
      print(model.name, d.reference, a);
      if (a.rtscPixels == 0) continue;  // e.g. mushroom has no suggestive contours
      expectBound(testing::boundFor(testing::kPlainShortfalls, model.name, d.reference, 95), a);
    }
  }
}

TEST(RtscReference, DefaultsRecallRtscFadedDrawings) {
  for (const Model& model : kModels) {
    RenderSession& session = sessionFor(model);
    const Scene scene = referenceScene(model);  // every threshold and trim at Photic's default
    for (const Drawn& d : kDrawn) {
      const std::string png = kReferences + model.name + "_" + d.reference + "_faded.png";
      const Agreement a = compareWith(session, scene, d.types, png);
      print(model.name, (std::string(d.reference) + " faded").c_str(), a);
      if (a.rtscPixels == 0) continue;  // knot1's faded ridges and suggestive contours are all light
      testing::Shortfall bound = testing::boundFor(testing::kFadedShortfalls, model.name, d.reference, 90);
      bound.precision = 0;
      expectBound(bound, a);
    }
  }
}

// rtsc's camera and depth range in Photic's working space (a prepared session).
testing::RtscView rtscView(const Model& model, const RenderSession& session, const Scene& scene) {
  const MeshTransform& transform = session.mesh().transform;
  const nlohmann::json camera = cameraJson(model);
  return {Projector(resolveCamera(scene.camera, transform), scene.output.width, scene.output.height),
          transform.lengthToNormalized(camera.at("near").get<double>()),
          transform.lengthToNormalized(camera.at("far").get<double>())};
}

// Photic's lines (the same extraction as above) under rtsc's own visibility
// and line rendering (rtsc_zbuffer.h): the agreement of line placement alone,
// apart from how the two programs decide what is hidden.
TEST(RtscReference, PlacementUnderRtscVisibility) {
  for (const Model& model : kModels) {
    RenderSession& session = sessionFor(model);
    const Scene scene = referenceScene(model);
    session.prepare(scene);
    const double ratio = featureSizeRatio(model, session);
    const Geometry& geometry = session.geometry();
    const Camera cam = resolveCamera(scene.camera, session.mesh().transform);
    const testing::RtscView view = rtscView(model, session, scene);
    const std::vector<double> depth = testing::meshDepth(geometry.mesh(), view);
    const PreparedLights lights = prepareLights(geometry, LightRig{});
    for (const Drawn& d : kDrawn) {
      std::vector<Polyline> lines;
      for (LineType t : d.types) {
        LineParameters params;
        params.trim = rtscTrim(t, ratio);
        params.contours.onCreases = false;  // rtsc's contours: smooth only, as above
        LineSet set = extractLines(t, geometry, lights, cam, params);
        if (t == LineType::Ridge || t == LineType::Valley)  // part of rtsc's visibility, as Photic's
          set.lines = testing::cullBackFaceSegments(set.lines, geometry.mesh(), geometry.vertexNormals(), cam);
        for (Polyline& l : set.lines) lines.push_back(std::move(l));
      }
      const RasterImage photic = testing::drawVisible(lines, view, depth);
      const std::string png = kReferences + model.name + "_" + d.reference + ".png";
      const Comparison c = compareDrawings(photic, "photic", readPng(png), png);
      if (const char* dir = std::getenv("PHOTIC_RTSC_OVERLAYS"))
        writeOverlay(photic, readPng(png), std::string(dir) + "/zbuffer", png);
      Agreement a;
      a.photicPixels = c.aToB.linePixels;
      a.rtscPixels = c.bToA.linePixels;
      if (c.aToB.within[2]) a.precision = *c.aToB.within[2];
      if (c.bToA.within[2]) a.recall = *c.bToA.within[2];
      print(model.name, (std::string(d.reference) + " z-buffer").c_str(), a);
      if (a.rtscPixels == 0) continue;
      expectBound(testing::boundFor(testing::kPlacementShortfalls, model.name, d.reference, 95), a);
    }
  }
}

// Where Photic's and rtsc's visible contours differ, the model's outline
// tells which is right: the outer outline of the coverage mask is always
// visible and, on these meshes, always on a contour (or, on fandisk, a
// crease). rtsc's z-buffer hides contour pieces there behind the next
// triangle's depth and offset. Per model: the share of outline pixels each
// drawing covers (within 2 px), and the precision of Photic's contours when
// its pixels on the outline count as right.
TEST(RtscReference, ContourDisagreementsAtTheOutline) {
  for (const Model& model : kModels) {
    RenderSession& session = sessionFor(model);
    const Scene scene = referenceScene(model);
    session.prepare(scene);
    const testing::RtscView view = rtscView(model, session, scene);
    const std::vector<double> depth = testing::meshDepth(session.geometry().mesh(), view);
    const int W = view.projector.width(), H = view.projector.height();
    auto covered = [&](int x, int y) {
      return x >= 0 && y >= 0 && x < W && y < H && std::isfinite(depth[std::size_t(y) * W + x]);
    };
    LineMask outline{W, H, std::vector<std::uint8_t>(std::size_t(W) * H, 0)};
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        bool edge = false;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) edge = edge || !covered(x + dx, y + dy);
        outline.line[std::size_t(y) * W + x] = covered(x, y) && edge;
      }
    const std::string png = kReferences + model.name + "_contours.png";
    const LineMask rtsc = lineMask(readPng(png));
    Scene smooth = scene;
    smooth.lineType(LineType::Contour).onCreases = false;  // rtsc's meaning, as above
    const LineMask photic = lineMask(renderTypes(session, smooth, {LineType::Contour}));
    const std::vector<std::int64_t> toRtsc = squaredDistanceTransform(rtsc),
                                     toPhotic = squaredDistanceTransform(photic),
                                     toOutline = squaredDistanceTransform(outline);
    constexpr std::int64_t k2px = 4;  // squared
    std::size_t outlinePx = 0, byRtsc = 0, byPhotic = 0, photicPx = 0, nearRtsc = 0, onOutline = 0;
    for (std::size_t i = 0; i < outline.line.size(); ++i) {
      if (outline.line[i]) {
        ++outlinePx;
        byRtsc += toRtsc[i] <= k2px;
        byPhotic += toPhotic[i] <= k2px;
      }
      if (photic.line[i]) {
        ++photicPx;
        nearRtsc += toRtsc[i] <= k2px;
        onOutline += toRtsc[i] > k2px && toOutline[i] <= k2px;
      }
    }
    auto pct = [](std::size_t a, std::size_t b) { return b ? 100.0 * double(a) / double(b) : 0.0; };
    const double rtscCover = pct(byRtsc, outlinePx), photicCover = pct(byPhotic, outlinePx);
    const double precision = pct(nearRtsc, photicPx), adjudicated = pct(nearRtsc + onOutline, photicPx);
    std::printf("%-9s outline %5zu px covered by rtsc's contours %5.1f %%, by Photic's %5.1f %%; "
                "Photic's contours near rtsc's %5.1f %%, near rtsc's or on the outline %5.1f %%\n",
                model.name, outlinePx, rtscCover, photicCover, precision, adjudicated);
    EXPECT_GE(adjudicated, 95) << model.name << ": Photic's contour pixels neither near rtsc's nor on the outline";
    // On the closed meshes with a smooth outline, Photic draws at least as
    // much of it as rtsc (0.5 points for rounding of the 2 px discs).
    const std::string name = model.name;
    if (name != "teapot" && name != "mushroom" && name != "fandisk")
      EXPECT_GE(photicCover, rtscCover - 0.5) << model.name << ": Photic's contours cover less of the outline";
  }
}

}  // namespace
}  // namespace photic
