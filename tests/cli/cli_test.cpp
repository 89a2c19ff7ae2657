// photic-render as a user runs it: exit codes, one-line messages, outputs.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "photic/output/writers.h"
#include "support/shell.h"
#include "cli_fixture.h"

TEST_F(Cli, HelpExitsZeroAndDocumentsLights) {
  const Outcome r = run("--help");
  EXPECT_EQ(r.code, 0) << r.err;
  for (const char* s : {"--light", "region=", "--pel-threshold", "--smooth-normals", "Exit codes", "--save-scene"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s;
}

TEST_F(Cli, MissingInputFile) {
  expectOneLineError(run("nothing.obj -o a.svg"), 1, {"nothing.obj"});
  expectOneLineError(run("nothing.json -o a.svg"), 1, {"nothing.json"});
}

TEST_F(Cli, EmptyAndRandomFiles) {
  std::string bytes;
  std::mt19937 rng(3);
  for (int i = 0; i < 2000; ++i) bytes.push_back(static_cast<char>(rng()));
  for (const std::string name : {"empty.obj", "empty.ply", "empty.json"}) {
    SCOPED_TRACE(name);
    expectOneLineError(run(write(name, "") + " -o a.svg"), 1, {name});
  }
  for (const std::string name : {"random.obj", "random.ply", "random.json"}) {
    SCOPED_TRACE(name);
    expectOneLineError(run(write(name, bytes) + " -o a.svg"), 1, {name});
  }
  EXPECT_EQ(listing().size(), 6u);  // the inputs only: no output appeared
}

TEST_F(Cli, TruncatedBinaryPly) {
  std::string ply =
      "ply\nformat binary_little_endian 1.0\nelement vertex 100\nproperty float x\nproperty float y\n"
      "property float z\nelement face 50\nproperty list uchar int vertex_indices\nend_header\n";
  for (int i = 0; i < 7; ++i) ply += std::string("\x00\x00\x80\x3f", 4);  // a few floats, then the end
  expectOneLineError(run(write("cut.ply", ply) + " -o a.svg -o a.png"), 1, {"cut.ply"});
  EXPECT_EQ(listing(), std::vector<std::string>{"cut.ply"});
}

TEST_F(Cli, NanCoordinates) {
  std::string obj = kOctahedron;
  obj.replace(0, 7, "v nan 0 0");
  expectOneLineError(run(write("nan.obj", obj) + " -o a.svg"), 1, {"nan.obj"});
}

TEST_F(Cli, DirectoryAsInput) {
  fs::create_directory(dir_ / "folder.obj");
  expectOneLineError(run("folder.obj -o a.svg"), 1, {"folder.obj"});
}

TEST_F(Cli, BowtieIsSplitWithAWarning) {
  // Two triangles that share one vertex only: a non-manifold vertex.
  write("bowtie.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv -1 0 0\nv -1 -1 0\nf 1 2 3\nf 1 4 5\n");
  const Outcome ok = run("bowtie.obj -o a.svg");
  EXPECT_EQ(ok.code, 0) << ok.err;
  bool warned = false;
  for (const auto& line : ok.errLines()) {
    EXPECT_EQ(line.rfind("photic-render: warning: ", 0), 0u) << line;
    warned |= line.find("manifold") != std::string::npos && line.find("bowtie.obj") != std::string::npos;
  }
  EXPECT_TRUE(warned) << ok.err;
  EXPECT_TRUE(fs::exists(dir_ / "a.svg"));
  EXPECT_NE(ok.out.find("wrote a.svg"), std::string::npos) << ok.out;

  fs::remove(dir_ / "a.svg");
  const Outcome strict = run("bowtie.obj --reject-non-manifold -o a.svg");
  EXPECT_EQ(strict.code, 1) << strict.err;
  const auto lines = strict.errLines();
  ASSERT_FALSE(lines.empty());
  EXPECT_NE(lines.back().find("bowtie.obj"), std::string::npos) << lines.back();
  EXPECT_FALSE(fs::exists(dir_ / "a.svg"));
}

TEST_F(Cli, NoWeldKeepsPatchesApart) {
  // Two triangles meeting by position only: welded, a warning names the file
  // and the square has one outline; with --no-weld no vertex is merged and
  // the diagonal seam is drawn as a boundary of both patches.
  write("patches.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\nf 4 5 6\n");
  const Outcome welded = run("patches.obj --lines boundaries -o a.svg");
  ASSERT_EQ(welded.code, 0) << welded.err;
  EXPECT_NE(welded.err.find("welded 2 duplicate vertices"), std::string::npos) << welded.err;
  const Outcome apart = run("patches.obj --lines boundaries --no-weld -o b.svg");
  ASSERT_EQ(apart.code, 0) << apart.err;
  EXPECT_EQ(apart.err.find("welded"), std::string::npos) << apart.err;
  auto count = [&](const char* file, const std::string& what) {
    std::ifstream in(dir_ / file);
    const std::string svg((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::size_t n = 0;
    for (std::size_t at = svg.find(what); at != std::string::npos; at = svg.find(what, at + 1)) ++n;
    return n;
  };
  // One closed outline welded; two closed triangles apart.
  EXPECT_EQ(count("a.svg", "<polygon "), 1u);
  EXPECT_EQ(count("b.svg", "<polygon "), 2u);
}

TEST_F(Cli, DegenerateFacesAreDroppedWithAWarning) {
  // The octahedron plus a zero-area sliver (three collinear points) and a
  // face with a repeated corner.
  std::string obj = kOctahedron;
  obj += "v 2 0 0\nv 3 0 0\nv 4 0 0\nf 7 8 9\nf 1 1 3\n";
  const Outcome r = run(write("degenerate.obj", obj) + " -o a.svg");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("photic-render: warning: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("degenerate"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(dir_ / "a.svg"));

  write("flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 3 0 0\nf 1 2 3\nf 2 3 4\nf 1 1 2\n");
  const Outcome bad = run("flat.obj -o b.svg");
  EXPECT_EQ(bad.code, 1) << bad.err;
  const auto lines = bad.errLines();
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines.back().rfind("photic-render: error: ", 0), 0u) << lines.back();
  EXPECT_NE(lines.back().find("flat.obj"), std::string::npos) << lines.back();
  EXPECT_FALSE(fs::exists(dir_ / "b.svg"));
}

TEST_F(Cli, BadFlagValuesAreUsageErrors) {
  write("m.obj", kOctahedron);
  const std::pair<const char*, const char*> cases[] = {
      {"--size 0x10", "--size"},
      {"--size abc", "--size"},
      {"--size 10x", "--size"},
      {"--size 40000x10", "--size"},
      {"--view 1", "--view"},
      {"--view 1,2,x", "--view"},
      {"--pel-threshold pX", "--pel-threshold"},
      {"--threshold ridges", "--threshold"},
      {"--threshold wiggles=2", "wiggles"},
      {"--threshold ridges=-1", "--threshold"},
      {"--trim creases=abc", "--trim"},
      {"--trim creases=-3", "--trim"},
      {"--trim pel=1", "pel"},
      {"--isophote-levels 0.5,2", "--isophote-levels"},
      {"--isophote-levels ''", "--isophote-levels"},
      {"--contours-on-creases maybe", "--contours-on-creases"},
      {"--shading phong", "--shading"},
      {"--optimize-light 'spot region=0,0,0,0.5'", "--optimize-light"},
      {"--optimize-light 'spot brighter region=0,0,0,0.5'", "brighter"},
      {"--optimize-light 'laser add-detail region=0,0,0,0.5'", "laser"},
      {"--optimize-light 'spot add-detail pos=1,2,3 region=0,0,0,0.5'", "pos"},
      {"--optimize-light 'spot add-detail'", "region"},
      {"--smooth-curvatures -1", "--smooth-curvatures"},
      {"--pel-threshold p120", "--pel-threshold"},
      {"--pel-threshold -1", "--pel-threshold"},
      {"--fov 0", "--fov"},
      {"--fov 180", "--fov"},
      {"--ortho -2", "--ortho"},
      {"--fov 30 --ortho 2", "--ortho"},
      {"--view 0,0 --eye 1,2,3", "--eye"},
      {"--eye 1,2", "--eye"},
      {"--target 0,0,0", "--target"},
      {"--lines pel,wiggles", "--lines"},
      {"--background black", "--background"},
      {"--threads 0", "--threads"},
      {"--smooth-normals=-1", "--smooth-normals"},
      {"--light 'spot pos=1,2,3'", "--light"},
      {"--light 'spot pos=1,2,3 region=0,0,0,0.5 colour=red'", "colour"},
      {"--light 'laser pos=1,2,3 region=0,0,0,0.5'", "--light"},
      {"--light 'directional region=0,0,0,0.5'", "--light"},
      {"--frobnicate", "--frobnicate"},
  };
  for (const auto& [flags, name] : cases) {
    SCOPED_TRACE(flags);
    expectOneLineError(run(std::string("m.obj -o a.svg ") + flags), 2, {name});
  }
  expectOneLineError(run("m.obj -o a.eps"), 2, {"a.eps"});
  expectOneLineError(run("m.obj"), 2, {"-o"});
  // A bad flag is reported as such even when the input is broken too.
  expectOneLineError(run("missing.obj -o a.svg --size 0x0"), 2, {"--size"});
  EXPECT_EQ(listing(), std::vector<std::string>{"m.obj"});
}

TEST_F(Cli, LineTypeFlagsReachTheSavedScene) {
  write("m.obj", kOctahedron);
  const Outcome r = run("m.obj -o a.png --lines creases,ridges,isophotes --shading toon --trim creases=20 "
                        "--threshold ridges=p10 --isophote-levels 0.25,0.5 --contours-on-creases off --save-scene s.json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(readFile((dir_ / "s.json").string()));
  EXPECT_EQ(j["shading"]["enabled"], true);
  EXPECT_EQ(j["shading"]["style"], "toon");
  EXPECT_EQ(j["lines"]["creases"]["enabled"], true);
  EXPECT_EQ(j["lines"]["creases"]["trim"], 20.0);
  EXPECT_EQ(j["lines"]["ridges"]["threshold"], "p10");
  EXPECT_EQ(j["lines"]["isophotes"]["levels"], (std::vector<double>{0.25, 0.5}));
  EXPECT_EQ(j["lines"]["contours"]["on_creases"], false);
  EXPECT_EQ(j["lines"]["pel"]["enabled"], false);
  // The octahedron's edges are creases of 109.5 degrees: drawn at trim 20,
  // none at 120.
  auto creasePixels = [&](const std::string& trim) {
    const Outcome o = run("m.obj -o c.png --lines creases --trim creases=" + trim);
    EXPECT_EQ(o.code, 0) << o.err;
    return darkPixels(photic::readPng((dir_ / "c.png").string()));
  };
  EXPECT_GT(creasePixels("20"), 500u);
  EXPECT_EQ(creasePixels("120"), 0u);
}

TEST_F(Cli, CompareWritesOneLabelledSheetOfEveryType) {
  write("m.obj", kOctahedron);
  const Outcome r = run("m.obj --compare --size 96x96 -o sheet.png");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto sheet = photic::readPng((dir_ / "sheet.png").string());
  // The shaded panel and one per comparison type, 96 px each, in a grid of
  // ceil(sqrt(n)) columns: far larger than one panel in both directions.
  EXPECT_GT(sheet.width, 3 * 96);
  EXPECT_GT(sheet.height, 3 * 96);
  EXPECT_GT(darkPixels(sheet), 1000u);
  expectOneLineError(run("m.obj --compare -o sheet.svg"), 2, {"sheet.svg", "--compare"});
  expectOneLineError(run("m.obj --compare -o s2.png --stats s.json"), 2, {"--stats"});
}

TEST_F(Cli, OptimizedLightIsPlacedOutsideOnTheRegionsSideAndSaved) {
  write("m.obj", kOctahedron);
  const Outcome r = run("m.obj -o a.svg --optimize-light 'spot add-detail region=1,0,0,0.5' --save-scene s.json");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("optimised spot light (add-detail)"), std::string::npos) << r.out;
  const auto j = nlohmann::json::parse(readFile((dir_ / "s.json").string()));
  ASSERT_EQ(j["lights"]["auxiliary"].size(), 1u);
  const auto& light = j["lights"]["auxiliary"][0];
  EXPECT_EQ(light["name"], "add-detail 1");
  EXPECT_EQ(light["type"], "spot");
  // The region is the vertex at +X: the light sits outside the unit
  // octahedron, on the +X side (SPEC 1.3 constraints).
  const double x = light["position"][0], y = light["position"][1], z = light["position"][2];
  EXPECT_GT(x, 1.0);
  EXPECT_GT(std::sqrt(x * x + y * y + z * z), 1.0);
  // Re-rendering the saved scene needs no optimisation and gives the same drawing.
  ASSERT_EQ(run("s.json -o b.svg").code, 0);
  EXPECT_EQ(readFile((dir_ / "a.svg").string()), readFile((dir_ / "b.svg").string()));
  // A region that holds no vertex names the flag.
  expectOneLineError(run("m.obj -o c.svg --optimize-light 'point remove-lines region=5,5,5,0.1'"), 1,
                     {"--optimize-light", "no vertex"});
}

TEST_F(Cli, NoPartialOutputOnFailure) {
  write("m.obj", kOctahedron);
  // The second output's folder is missing: nothing at all is written.
  const Outcome r = run("m.obj -o a.svg -o missing/b.png");
  expectOneLineError(r, 1, {"missing/b.png"});
  // An output path that is a directory.
  fs::create_directory(dir_ / "taken.svg");
  expectOneLineError(run("m.obj -o taken.svg"), 1, {"taken.svg"});
  EXPECT_EQ(listing(), (std::vector<std::string>{"m.obj", "taken.svg"}));
}

TEST_F(Cli, EyeWithoutTargetLooksAtTheBoundingCentre) {
  write("m.obj", kOctahedron);
  const Outcome r = run("m.obj --eye 0.5,0.5,4 --up 0,1,0 -o a.svg --save-scene s.json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(readFile(dir_ / "s.json"));
  EXPECT_EQ(j["camera"]["look_at"]["target"], nlohmann::json::parse("[0.0, 0.0, 0.0]"));
  EXPECT_EQ(j["camera"]["look_at"]["eye"], nlohmann::json::parse("[0.5, 0.5, 4.0]"));
  // --target alone adjusts a look_at scene.
  const Outcome t = run("s.json --target 0.25,0,0 -o b.svg");
  EXPECT_EQ(t.code, 0) << t.err;
}

TEST_F(Cli, SavedSceneRerendersByteIdentical) {
  fs::create_directory(dir_ / "scenes");
  fs::create_directory(dir_ / "models");
  fs::copy_file(asset("spot.obj"), dir_ / "models/spot.obj");
  const std::string flags = std::string("models/spot.obj") +
                            " --size 400x300 --view 35,20 --hidden --lines pel,contours,mesh-contours"
                            " --pel-threshold p30 --smooth-normals --background transparent"
                            " --light 'spot pos=0,1,2 region=0,0.2,0.3,0.3 intensity=1.5 atten=1,0.1,0'";
  const Outcome first = run(flags + " -o a.svg -o a.png --save-scene scenes/s.json");
  ASSERT_EQ(first.code, 0) << first.err;
  for (const char* f : {"wrote a.svg", "wrote a.png", "wrote scenes/s.json"})
    EXPECT_NE(first.out.find(f), std::string::npos) << first.out;
  const std::string saved = readFile(dir_ / "scenes/s.json");
  EXPECT_NE(saved.find("\"photic_scene\": 1"), std::string::npos);
  // Relative to the scene file's folder, so the pair can be moved together.
  EXPECT_NE(saved.find("\"path\": \"../models/spot.obj\""), std::string::npos) << saved;

  const Outcome second = run("scenes/s.json -o b.svg --save-scene scenes/t.json");
  ASSERT_EQ(second.code, 0) << second.err;
  EXPECT_EQ(readFile(dir_ / "a.svg"), readFile(dir_ / "b.svg"));
  EXPECT_EQ(saved, readFile(dir_ / "scenes/t.json"));
  // The transparent background reached the PNG.
  const auto png = photic::readPng((dir_ / "a.png").string());
  EXPECT_EQ(png.width, 400);
  EXPECT_EQ(png.height, 300);
  EXPECT_EQ(png.rgba[3], 0);
}

TEST_F(Cli, ThreadCountDoesNotChangeTheDrawing) {
  const std::string in = quote(asset("fandisk.obj")) + " --view 30,25 --hidden --size 512x512 ";
  ASSERT_EQ(run(in + "--threads 1 -o one.svg").code, 0);
  ASSERT_EQ(run(in + "--threads 2 -o two.svg").code, 0);
  const std::string one = readFile(dir_ / "one.svg");
  EXPECT_GT(one.size(), 1000u);
  EXPECT_EQ(one, readFile(dir_ / "two.svg"));
}

TEST_F(Cli, StatsJsonHasTheKeys) {
  const Outcome r = run(quote(asset("cow.obj")) + " --size 256x256 -o a.svg --stats stats.json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(readFile(dir_ / "stats.json"));
  EXPECT_GT(j["mesh"]["vertices"].get<int>(), 1000);
  EXPECT_GT(j["mesh"]["faces"].get<int>(), 1000);
  EXPECT_TRUE(j["mesh"]["warnings"].is_array());
  for (const char* type : {"pel", "contours"}) {
    SCOPED_TRACE(type);
    EXPECT_GT(j["lines"][type]["polylines"].get<int>(), 0);
    EXPECT_GT(j["lines"][type]["visible_length_px"].get<double>(), 0);
  }
  for (const char* stage : {"load", "geometry", "lights", "pel", "contours", "visibility", "projection", "svg"})
    EXPECT_TRUE(j["timings_ms"].contains(stage)) << stage;
}

TEST_F(Cli, EveryBundledMeshRendersToSvgAndPng) {
  std::vector<fs::path> meshes;
  for (const auto& e : fs::directory_iterator(std::string(PHOTIC_SOURCE_DIR) + "/assets/meshes"))
    if (e.path().extension() == ".obj") meshes.push_back(e.path());
  std::sort(meshes.begin(), meshes.end());
  ASSERT_GE(meshes.size(), 7u);
  for (const auto& mesh : meshes) {
    SCOPED_TRACE(mesh.filename().string());
    const std::string stem = mesh.stem().string();
    const Outcome r = run(quote(mesh.string()) + " --size 512x512 -o " + stem + ".svg -o " + stem + ".png");
    ASSERT_EQ(r.code, 0) << r.err;
    const std::string svg = (dir_ / (stem + ".svg")).string();
    EXPECT_EQ(std::system(("xmllint --noout " + quote(svg)).c_str()), 0);
    EXPECT_NE(readFile(svg).find("<poly"), std::string::npos);
    const auto png = photic::readPng((dir_ / (stem + ".png")).string());
    EXPECT_EQ(png.width, 512);
    // A drawing, not a few specks. The lightest is fandisk (~1,800 px at
    // 512²): its right-hand outline is a sharp crease seen edge-on, where the
    // smooth contour lies on back faces and is hidden (docs/visibility.md);
    // creases or mesh contours draw it, and are not in the default set.
    EXPECT_GT(darkPixels(png), 1500u);
  }
}
