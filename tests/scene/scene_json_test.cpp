// Scene files: round trip of every field, strict parsing, file errors, paths.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <string>

#include "photic/core/error.h"
#include "photic/scene/scene_io.h"

namespace fs = std::filesystem;
using namespace photic;

namespace {

class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() /
            ("photic-scene-" + std::string(info->name()) + "-" + std::to_string(std::random_device{}()));
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }
  std::string write(const std::string& name, const std::string& text) const {
    const fs::path p = path_ / name;
    fs::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }

 private:
  fs::path path_;
};

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

// Fails unless f throws an InputError whose message contains every piece.
template <class F>
void expectInputError(F&& f, std::initializer_list<std::string> pieces) {
  try {
    f();
    ADD_FAILURE() << "no InputError thrown";
  } catch (const InputError& e) {
    const std::string what = e.what();
    for (const auto& p : pieces) EXPECT_NE(what.find(p), std::string::npos) << "'" << p << "' not in: " << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << "message is not one line: " << what;
  }
}

LineStyle style(const char* color, double width, double opacity, bool dashed) {
  LineStyle s;
  s.color = color;
  s.width = width;
  s.opacity = opacity;
  s.dashed = dashed;
  return s;
}

// A scene in which every field differs from its default.
Scene everyField() {
  Scene s;
  s.mesh.path = "models/statue.ply";
  s.mesh.rejectNonManifold = true;
  s.mesh.weldVertices = false;
  s.geometry.smoothNormals = true;
  s.geometry.smoothingRadius = 0.0375;
  s.geometry.curvatureSmoothing = 1.5;
  s.camera.view = OrbitView{12.5, -33.25, 2.75};
  s.camera.projection = Camera::Projection::Orthographic;
  s.camera.fovYDegrees = 47.5;
  s.camera.orthoHeight = 3.125;
  s.lights.main = MainLight::EyePoint;
  s.lights.mainIntensity = 0.8;
  SceneLight spot;
  spot.type = AuxiliaryLight::Type::Spot;
  spot.position = {0.5, 1, 2};
  spot.direction = {0, -1, 0};
  spot.intensity = 1.2;
  spot.kc = 0.9, spot.kl = 0.1, spot.kq = 0.01;
  spot.cutoffDegrees = 40;
  spot.region = SphereRegion{{0.1, 0.2, 0.0}, 0.3};
  spot.name = "left eye";
  SceneLight point;
  point.enabled = false;
  point.type = AuxiliaryLight::Type::Point;
  point.position = {-1, 0.25, 3};
  point.region = VertexRegion{4, 8, 15, 16, 23, 42};
  SceneLight dir;
  dir.type = AuxiliaryLight::Type::Directional;
  dir.direction = {1, 0, 0};
  dir.region = SphereRegion{{0, 0, 0}, 1e-3};
  s.lights.auxiliary = {spot, point, dir};
  s.lineType(LineType::Pel) = {false, {StrengthThreshold::Mode::Absolute, 0.123456789012345}, 0, {}, true,
                               style("#102030", 2.5, 0.5, true), style("#a0b0c0", 0.4, 0.25, false)};
  s.lineType(LineType::Contour) = {false, {StrengthThreshold::Mode::Percentile, 12.5}, 0, {}, false,
                                   style("#ff0000", 3, 0.75, true), style("#00ff00", 0.6, 0.3, false)};
  s.lineType(LineType::MeshContour) = {true, {StrengthThreshold::Mode::Absolute, 2}, 0, {}, true,
                                       style("#0000ff", 1.1, 0.9, true), style("#123456", 0.7, 0.1, false)};
  s.lineType(LineType::SuggestiveContour).enabled = true;
  s.lineType(LineType::SuggestiveContour).trim = 0.0025;
  s.lineType(LineType::Isophote).levels = {0.1, 0.35, 0.9};
  s.lineType(LineType::Contour).onCreases = false;
  s.output = {640, 480, Background::Transparent, true};
  s.shading = {true, ShadingStyle::Toon, 5, 0.125};
  s.lineType(LineType::Crease).trim = 42.5;
  s.visibility.offset = 0.25;
  s.visibility.contourOffset = 1.75;
  s.visibility.refinementSteps = 7;
  // Every strokes field off its default.
  StrokeParameters& k = s.strokes.parameters;
  k.enabled = true;
  k.segmentation = Segmentation::CurvatureBreaks;
  k.affinity = {AffinityMeasure::Figure8, 6.5, 1.5, 20};
  k.discretization = Discretization::KMeans;
  k.levels = {10, 40};
  k.referenceSamples = 1500;
  k.minSamplesPerStroke = 5;
  k.spacing = 2.5;
  k.tangentRadius = 5;
  k.lambda = 2;
  k.overshoot = 9;
  k.curvatureContinuation = false;
  k.perturbation = 0.8;
  k.seed = 123456789012ull;
  k.minLength = 3;
  k.order = StrokeOrder::Depth;
  k.sketchyRounds = 3;
  k.opacity = 0.5;
  k.colorByStroke = true;
  k.types = {LineType::Contour, LineType::Pel};
  k.breakWindow = 6;
  k.breakAngleDegrees = 45;
  s.strokes.style = {"#203040", 2.0, 0.9, false};
  s.strokes.layerPerType = true;
  s.strokes.hiddenLevels = {1};
  return s;
}

void expectSameStyle(const LineStyle& a, const LineStyle& b) {
  EXPECT_EQ(a.color, b.color);
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.opacity, b.opacity);
  EXPECT_EQ(a.dashed, b.dashed);
}

void expectSameScene(const Scene& a, const Scene& b) {
  EXPECT_EQ(a.mesh.path, b.mesh.path);
  EXPECT_EQ(a.mesh.rejectNonManifold, b.mesh.rejectNonManifold);
  EXPECT_EQ(a.mesh.weldVertices, b.mesh.weldVertices);
  EXPECT_EQ(a.geometry.smoothNormals, b.geometry.smoothNormals);
  EXPECT_EQ(a.geometry.smoothingRadius, b.geometry.smoothingRadius);
  EXPECT_EQ(a.geometry.curvatureSmoothing, b.geometry.curvatureSmoothing);
  ASSERT_EQ(a.camera.view.index(), b.camera.view.index());
  if (const auto* o = std::get_if<OrbitView>(&a.camera.view)) {
    const auto& p = std::get<OrbitView>(b.camera.view);
    EXPECT_EQ(o->azimuthDegrees, p.azimuthDegrees);
    EXPECT_EQ(o->elevationDegrees, p.elevationDegrees);
    EXPECT_EQ(o->distance, p.distance);
  } else {
    const auto& l = std::get<LookAtView>(a.camera.view);
    const auto& m = std::get<LookAtView>(b.camera.view);
    EXPECT_EQ(l.eye, m.eye);
    EXPECT_EQ(l.target, m.target);
    EXPECT_EQ(l.up, m.up);
  }
  EXPECT_EQ(a.camera.projection, b.camera.projection);
  EXPECT_EQ(a.camera.fovYDegrees, b.camera.fovYDegrees);
  EXPECT_EQ(a.camera.orthoHeight, b.camera.orthoHeight);
  EXPECT_EQ(a.lights.main, b.lights.main);
  EXPECT_EQ(a.lights.mainIntensity, b.lights.mainIntensity);
  ASSERT_EQ(a.lights.auxiliary.size(), b.lights.auxiliary.size());
  for (std::size_t i = 0; i < a.lights.auxiliary.size(); ++i) {
    const SceneLight &x = a.lights.auxiliary[i], &y = b.lights.auxiliary[i];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.enabled, y.enabled);
    EXPECT_EQ(x.type, y.type);
    EXPECT_EQ(x.position, y.position);
    EXPECT_EQ(x.direction, y.direction);
    EXPECT_EQ(x.intensity, y.intensity);
    EXPECT_EQ(x.kc, y.kc);
    EXPECT_EQ(x.kl, y.kl);
    EXPECT_EQ(x.kq, y.kq);
    EXPECT_EQ(x.cutoffDegrees, y.cutoffDegrees);
    ASSERT_EQ(x.region.index(), y.region.index());
    if (const auto* s = std::get_if<SphereRegion>(&x.region)) {
      EXPECT_EQ(s->center, std::get<SphereRegion>(y.region).center);
      EXPECT_EQ(s->radius, std::get<SphereRegion>(y.region).radius);
    } else {
      EXPECT_EQ(std::get<VertexRegion>(x.region), std::get<VertexRegion>(y.region));
    }
  }
  for (LineType t : sceneLineTypes()) {
    SCOPED_TRACE(toString(t));
    const LineTypeSettings &x = a.lineType(t), &y = b.lineType(t);
    EXPECT_EQ(x.enabled, y.enabled);
    EXPECT_EQ(x.threshold.mode, y.threshold.mode);
    EXPECT_EQ(x.threshold.value, y.threshold.value);
    EXPECT_EQ(x.trim, y.trim);
    EXPECT_EQ(x.levels, y.levels);
    EXPECT_EQ(x.fadeByStrength, y.fadeByStrength);
    EXPECT_EQ(x.onCreases, y.onCreases);
    expectSameStyle(x.visible, y.visible);
    expectSameStyle(x.hidden, y.hidden);
  }
  EXPECT_EQ(a.output.width, b.output.width);
  EXPECT_EQ(a.output.height, b.output.height);
  EXPECT_EQ(a.output.background, b.output.background);
  EXPECT_EQ(a.output.hiddenLines, b.output.hiddenLines);
  EXPECT_EQ(a.shading.enabled, b.shading.enabled);
  EXPECT_EQ(a.shading.style, b.shading.style);
  EXPECT_EQ(a.shading.toonBands, b.shading.toonBands);
  EXPECT_EQ(a.shading.ambient, b.shading.ambient);
  EXPECT_EQ(a.visibility.offset, b.visibility.offset);
  EXPECT_EQ(a.visibility.contourOffset, b.visibility.contourOffset);
  EXPECT_EQ(a.visibility.refinementSteps, b.visibility.refinementSteps);
  EXPECT_TRUE(a.strokes == b.strokes);
}

const char* kMinimal = R"({"photic_scene": 1, "mesh": {"path": "m.obj"}})";

// kMinimal with `key: value` added inside the object at `where` ("" = top level).
std::string withField(const std::string& object, const std::string& field) {
  return std::string(R"({"photic_scene": 1, "mesh": {"path": "m.obj"}, )") + (object.empty() ? field : "\"" + object + "\": {" + field + "}") + "}";
}

}  // namespace

TEST(SceneDefaults, ArtistFacingValues) {
  const Scene s;
  EXPECT_TRUE(s.lineType(LineType::Pel).enabled);
  EXPECT_TRUE(s.lineType(LineType::Contour).enabled);
  EXPECT_TRUE(s.lineType(LineType::Contour).onCreases);  // the outline along creases seen edge-on
  EXPECT_FALSE(s.lineType(LineType::MeshContour).enabled);
  EXPECT_TRUE(s.lineType(LineType::Boundary).enabled);  // a flat or open model shows its outline
  EXPECT_EQ(s.lineType(LineType::Pel).threshold.mode, kDefaultPelThreshold.mode);
  EXPECT_EQ(s.lineType(LineType::Pel).threshold.value, kDefaultPelThreshold.value);
  EXPECT_EQ(s.lineType(LineType::Pel).visible.color, "#000000");
  EXPECT_EQ(s.lineType(LineType::Pel).visible.width, 1.2);
  EXPECT_EQ(s.lineType(LineType::Contour).visible.color, "#1f3fbf");  // dissertation: contours blue
  EXPECT_EQ(s.lineType(LineType::SuggestiveContour).visible.color, "#d02020");
  EXPECT_EQ(s.lineType(LineType::Ridge).visible.color, "#00a8c0");
  EXPECT_EQ(s.lineType(LineType::Contour).visible.width, 1.8);
  EXPECT_EQ(s.lineType(LineType::Pel).hidden.color, "#9a9a9a");
  EXPECT_TRUE(s.lineType(LineType::Pel).hidden.dashed);
  EXPECT_EQ(s.lineType(LineType::Pel).hidden.width, 0.8);
  EXPECT_EQ(s.output.width, 1024);
  EXPECT_EQ(s.output.height, 1024);
  EXPECT_EQ(s.output.background, Background::White);
  EXPECT_FALSE(s.output.hiddenLines);
  const auto& o = std::get<OrbitView>(s.camera.view);
  EXPECT_EQ(o.azimuthDegrees, 0);
  EXPECT_EQ(o.elevationDegrees, 0);
  EXPECT_EQ(o.distance, 0);
  EXPECT_EQ(s.camera.fovYDegrees, 30);
  EXPECT_EQ(s.camera.projection, Camera::Projection::Perspective);
}

// Every line type has a default colour of its own, so the GUI's swatches and
// a drawing with several types tell them apart (ridges and valleys included).
TEST(SceneDefaults, EveryLineTypeHasItsOwnColour) {
  const Scene s;
  std::set<std::string> colours;
  for (int i = 0; i < kLineTypeCount; ++i) {
    const std::string c = s.lineType(LineType(i)).visible.color;
    EXPECT_TRUE(colours.insert(c).second) << toString(LineType(i)) << " repeats " << c;
  }
  EXPECT_EQ(colours.size(), std::size_t(kLineTypeCount));
}

TEST(SceneJson, RoundTripsEveryFieldOrbit) {
  const Scene s = everyField();
  const std::string text = toJson(s);
  const Scene back = fromJson(text, "mem.json");
  expectSameScene(s, back);
  EXPECT_EQ(toJson(back), text);
}

TEST(SceneJson, RoundTripsEveryFieldLookAt) {
  Scene s = everyField();
  s.camera.view = LookAtView{{1.5, -2.25, 7}, {0.125, 0.5, -0.75}, {0, 0, 1}};
  s.camera.projection = Camera::Projection::Perspective;
  const std::string text = toJson(s);
  const Scene back = fromJson(text, "mem.json");
  expectSameScene(s, back);
  EXPECT_EQ(toJson(back), text);
}

TEST(SceneJson, MissingKeysTakeDefaults) {
  const Scene s = fromJson(kMinimal, "min.json");
  Scene d;
  d.mesh.path = "m.obj";
  expectSameScene(d, s);
}

TEST(SceneJson, ThresholdAcceptsStringsAndNumbers) {
  Scene s = fromJson(withField("lines", R"("pel": {"threshold": "p60"})"), "t.json");
  EXPECT_EQ(s.lineType(LineType::Pel).threshold.mode, StrengthThreshold::Mode::Percentile);
  EXPECT_EQ(s.lineType(LineType::Pel).threshold.value, 60);
  s = fromJson(withField("lines", R"("pel": {"threshold": 0.2})"), "t.json");
  EXPECT_EQ(s.lineType(LineType::Pel).threshold.mode, StrengthThreshold::Mode::Absolute);
  EXPECT_EQ(s.lineType(LineType::Pel).threshold.value, 0.2);
  expectInputError([] { fromJson(withField("lines", R"("pel": {"threshold": "pX"})"), "t.json"); },
                   {"t.json", "lines.pel.threshold"});
  expectInputError([] { fromJson(withField("lines", R"("pel": {"threshold": "p150"})"), "t.json"); },
                   {"t.json", "lines.pel.threshold"});
}

TEST(SceneJson, UnknownKeysAreRejectedByName) {
  expectInputError([] { fromJson(withField("", R"("colour": 1)"), "typo.json"); }, {"typo.json", "colour"});
  expectInputError([] { fromJson(withField("output", R"("widht": 10)"), "typo.json"); },
                   {"typo.json", "output.widht"});
  expectInputError([] { fromJson(withField("lines", R"("pel": {"visible": {"colr": "#000000"}})"), "typo.json"); },
                   {"typo.json", "lines.pel.visible.colr"});
  expectInputError([] { fromJson(withField("lines", R"("pels": {})"), "typo.json"); }, {"lines.pels"});
  expectInputError([] { fromJson(withField("camera", R"("orbit": {"azimut": 3})"), "typo.json"); },
                   {"camera.orbit.azimut"});
  expectInputError(
      [] {
        fromJson(withField("lights", R"("auxiliary": [{"pos": [0,0,1], "region": {"center": [0,0,0], "radius": 1}}])"),
                 "typo.json");
      },
      {"lights.auxiliary[0].pos"});
}

TEST(SceneJson, StrokesValuesNameTheField) {
  expectInputError([] { fromJson(withField("strokes", R"("segmentation": "watershed")"), "bad.json"); },
                   {"bad.json", "strokes.segmentation", "watershed"});
  expectInputError([] { fromJson(withField("strokes", R"("levels": [60, "x"])"), "bad.json"); }, {"strokes.levels[1]"});
  expectInputError([] { fromJson(withField("strokes", R"("levels": [])"), "bad.json"); }, {"bad.json", "level"});
  expectInputError([] { fromJson(withField("strokes", R"("sigma": -2)"), "bad.json"); }, {"bad.json", "sigma"});
  expectInputError([] { fromJson(withField("strokes", R"("seed": -1)"), "bad.json"); }, {"strokes.seed"});
  expectInputError([] { fromJson(withField("strokes", R"("types": ["pel", "lines"])"), "bad.json"); },
                   {"strokes.types[1]"});
  expectInputError([] { fromJson(withField("strokes", R"("sigmaa": 3)"), "bad.json"); }, {"strokes.sigmaa"});
}

TEST(SceneJson, WrongTypesAndValuesNameTheField) {
  expectInputError([] { fromJson(withField("output", R"("width": "big")"), "bad.json"); }, {"bad.json", "output.width"});
  expectInputError([] { fromJson(withField("output", R"("width": 10.5)"), "bad.json"); }, {"output.width"});
  expectInputError([] { fromJson(withField("output", R"("width": -5)"), "bad.json"); }, {"output.width"});
  expectInputError([] { fromJson(withField("output", R"("height": 0)"), "bad.json"); }, {"output.height"});
  expectInputError([] { fromJson(withField("output", R"("background": "black")"), "bad.json"); },
                   {"output.background", "black"});
  expectInputError([] { fromJson(withField("output", R"("hidden_lines": 1)"), "bad.json"); }, {"output.hidden_lines"});
  expectInputError([] { fromJson(withField("shading", R"("style": "phong")"), "bad.json"); },
                   {"shading.style", "phong"});
  expectInputError([] { fromJson(withField("shading", R"("toon_bands": 0)"), "bad.json"); }, {"shading.toon_bands"});
  expectInputError([] { fromJson(withField("camera", R"("projection": "fisheye")"), "bad.json"); },
                   {"camera.projection", "fisheye"});
  expectInputError([] { fromJson(withField("camera", R"("fov": 180)"), "bad.json"); }, {"camera.fov"});
  expectInputError([] { fromJson(withField("camera", R"("fov": 1e999)"), "bad.json"); }, {"bad.json"});
  expectInputError([] { fromJson(withField("camera", R"("look_at": {"eye": [0, 0]})"), "bad.json"); },
                   {"camera.look_at.eye"});
  expectInputError([] { fromJson(withField("camera", R"("orbit": {}, "look_at": {})"), "bad.json"); }, {"camera"});
  expectInputError([] { fromJson(withField("lights", R"("main": {"type": "sun"})"), "bad.json"); },
                   {"lights.main.type", "sun"});
  expectInputError([] { fromJson(withField("lights", R"("auxiliary": [{"type": "laser"}])"), "bad.json"); },
                   {"lights.auxiliary[0].type", "laser"});
  expectInputError(
      [] { fromJson(withField("lights", R"("auxiliary": [{"region": {"center": [0,0,0], "radius": -1}}])"), "bad.json"); },
      {"lights.auxiliary[0].region.radius"});
  expectInputError([] { fromJson(withField("lights", R"("auxiliary": [{"position": [0,0,1]}])"), "bad.json"); },
                   {"lights.auxiliary[0].region"});
  expectInputError([] { fromJson(withField("lines", R"("pel": {"visible": {"color": "black"}})"), "bad.json"); },
                   {"lines.pel.visible.color"});
  expectInputError([] { fromJson(withField("lines", R"("pel": {"visible": {"width": -1}})"), "bad.json"); },
                   {"lines.pel.visible.width"});
  expectInputError([] { fromJson(withField("geometry", R"("smoothing_radius": -0.1)"), "bad.json"); },
                   {"geometry.smoothing_radius"});
  expectInputError([] { fromJson(R"({"photic_scene": 2, "mesh": {"path": "m.obj"}})", "v.json"); }, {"v.json", "version"});
  expectInputError([] { fromJson(R"({"mesh": {"path": "m.obj"}})", "v.json"); }, {"v.json", "photic_scene"});
  expectInputError([] { fromJson(R"({"photic_scene": 1})", "v.json"); }, {"v.json", "mesh"});
  expectInputError([] { fromJson("[1, 2, 3]", "v.json"); }, {"v.json", "object"});
}

TEST(SceneFile, BrokenFilesNameTheFile) {
  TempDir dir;
  std::string bytes;
  std::mt19937 rng(7);
  for (int i = 0; i < 400; ++i) bytes.push_back(static_cast<char>(rng()));
  const std::string full = toJson(everyField());
  const std::string cases[][2] = {{"empty.json", ""},
                                  {"blank.json", "  \n\t "},
                                  {"garbage.json", bytes},
                                  {"text.json", "this is not json"},
                                  {"truncated.json", full.substr(0, full.size() / 2)},
                                  {"nan.json", R"({"photic_scene": 1, "mesh": {"path": "m.obj"}, "camera": {"fov": NaN}})"}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c[0]);
    const std::string path = dir.write(c[0], c[1]);
    expectInputError([&] { loadScene(path); }, {path});
  }
  expectInputError([&] { loadScene((dir.path() / "missing.json").string()); }, {"missing.json"});
  expectInputError([&] { loadScene(dir.path().string()); }, {dir.path().string(), "directory"});
}

TEST(SceneFile, RelativeMeshPathResolvedAgainstSceneFolder) {
  TempDir dir;
  const std::string scenePath =
      dir.write("scenes/deep/a.json", R"({"photic_scene": 1, "mesh": {"path": "../../models/m.obj"}})");
  const Scene s = loadScene(scenePath);
  EXPECT_EQ(fs::path(s.mesh.path), (dir.path() / "models/m.obj").lexically_normal());

  // Saved next to another folder, the path is rewritten relative to that folder.
  const std::string other = (dir.path() / "elsewhere" / "b.json").string();
  fs::create_directories(dir.path() / "elsewhere");
  saveScene(s, other);
  const Scene t = loadScene(other);
  EXPECT_EQ(fs::path(t.mesh.path), (dir.path() / "models/m.obj").lexically_normal());
  EXPECT_NE(readFile(other).find("\"../models/m.obj\""), std::string::npos) << readFile(other);
}

TEST(SceneFile, AbsoluteMeshPathKeptWhenNoRelativeFormExists) {
  TempDir dir;
  const std::string scenePath =
      dir.write("a.json", R"({"photic_scene": 1, "mesh": {"path": "/data/models/m.obj"}})");
  EXPECT_EQ(loadScene(scenePath).mesh.path, "/data/models/m.obj");
}

TEST(SceneFile, SaveOfLoadIsStable) {
  TempDir dir;
  Scene s = everyField();
  s.mesh.path = (dir.path() / "mesh.obj").string();
  const std::string first = (dir.path() / "first.json").string();
  saveScene(s, first);
  EXPECT_NE(readFile(first).find("\"mesh.obj\""), std::string::npos);
  const std::string second = (dir.path() / "second.json").string();
  saveScene(loadScene(first), second);
  EXPECT_EQ(readFile(first), readFile(second));
  expectSameScene(loadScene(first), s);
}

TEST(SceneFile, SaveIsAtomicAndReportsBadFolders) {
  TempDir dir;
  const std::string target = (dir.path() / "keep.json").string();
  dir.write("keep.json", "old contents");
  expectInputError([&] { saveScene(Scene{}, (dir.path() / "nope" / "x.json").string()); }, {"x.json"});
  EXPECT_EQ(readFile(target), "old contents");
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir.path())) files += e.is_regular_file();
  EXPECT_EQ(files, 1u);
}

TEST(SceneValidate, RejectsOutOfRangeValues) {
  Scene s;
  s.mesh.path = "m.obj";
  EXPECT_NO_THROW(validateScene(s));
  auto rejects = [&](auto mutate, const std::string& field) {
    Scene bad = s;
    mutate(bad);
    try {
      validateScene(bad);
      ADD_FAILURE() << field << " accepted";
    } catch (const ParameterError& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  rejects([](Scene& x) { x.output.width = 0; }, "output.width");
  rejects([](Scene& x) { x.camera.fovYDegrees = 0; }, "camera.fov");
  rejects([](Scene& x) { x.camera.view = LookAtView{{1, 1, 1}, {1, 1, 1}, {0, 1, 0}}; }, "camera.look_at");
  rejects([](Scene& x) { x.lineType(LineType::Pel).threshold.value = std::nan(""); }, "lines.pel.threshold");
  rejects([](Scene& x) { x.lineType(LineType::Contour).visible.opacity = 2; }, "lines.contours.visible.opacity");
  rejects([](Scene& x) { x.visibility.refinementSteps = -1; }, "visibility.refinement_steps");
  rejects([](Scene& x) { x.mesh.path.clear(); }, "mesh.path");
  rejects([](Scene& x) { x.shading.toonBands = 0; }, "shading.toon_bands");
  rejects([](Scene& x) { x.geometry.curvatureSmoothing = -1; }, "geometry.curvature_smoothing");
  rejects([](Scene& x) { x.shading.ambient = 1.5; }, "shading.ambient");
  rejects(
      [](Scene& x) {
        SceneLight l;
        l.type = AuxiliaryLight::Type::Directional;
        l.region = SphereRegion{{0, 0, 0}, 1};
        x.lights.auxiliary.push_back(l);
      },
      "lights.auxiliary[0].direction");
}

TEST(SceneThreshold, ShortestTextRoundTrips) {
  EXPECT_EQ(toString({StrengthThreshold::Mode::Percentile, 60}), "p60");
  EXPECT_EQ(toString({StrengthThreshold::Mode::Absolute, 0.2}), "0.2");
  const StrengthThreshold t{StrengthThreshold::Mode::Absolute, 0.1 + 0.2};
  const StrengthThreshold back = parseStrengthThreshold(toString(t));
  EXPECT_EQ(back.value, t.value);
}
