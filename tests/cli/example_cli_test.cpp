// photic-render's example-shading flags end to end (issue 11): a render with
// an example, its stats and scene, and bad values and files.
#include <nlohmann/json.hpp>

#include "cli_fixture.h"
#include "photic/output/writers.h"
#include "photic/scene/scene_io.h"

namespace {

class ExampleCli : public Cli {};

std::string style(const std::string& name) { return std::string(PHOTIC_SOURCE_DIR) + "/assets/styles/" + name; }

}  // namespace

TEST_F(ExampleCli, ShadesFromAnExampleAndSavesIt) {
  const Outcome r = run(quote(asset("spot.obj")) + " --size 128x128 --shading-example " +
                        quote(style("hatching-pencil-style.png")) + " --example-source " +
                        quote(style("hatching-sphere-source.png")) +
                        " --kappa-far 12 -o a.png --stats st.json --save-scene s.json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto stats = nlohmann::json::parse(readFile(dir_ / "st.json"));
  ASSERT_TRUE(stats.contains("example"));
  EXPECT_EQ(stats["example"]["method"], "feature-guided");
  EXPECT_GT(int(stats["example"]["levels"]), 0);
  EXPECT_GT(double(stats["example"]["coherent_share"]), 0.0);
  EXPECT_GT(double(stats["timings_ms"]["example"]), 0.0);
  const photic::Scene saved = photic::loadScene((dir_ / "s.json").string());
  EXPECT_TRUE(saved.shading.enabled);
  EXPECT_EQ(saved.shading.example.kappaFar, 12);
  EXPECT_EQ(saved.shading.example.style, style("hatching-pencil-style.png"));
  // The saved scene draws the same bytes.
  ASSERT_EQ(run("s.json -o b.png").code, 0);
  EXPECT_EQ(readFile(dir_ / "a.png"), readFile(dir_ / "b.png"));
  // Example flags with a scene file that names an example.
  EXPECT_EQ(run("s.json --example-method analogy -o c.png").code, 0);
}

TEST_F(ExampleCli, BadExampleFlagsAndFilesAreNamed) {
  const std::string in = quote(asset("spot.obj")) + " --size 64x64 -o a.png ";
  const std::string ex = "--shading-example " + quote(style("hatching-pencil-style.png")) + " ";
  expectOneLineError(run(in + "--shading-example missing.png"), 2, {"--shading-example", "missing.png"});
  expectOneLineError(run(in + "--kappa 3"), 2, {"--kappa", "--shading-example"});
  expectOneLineError(run(in + ex + "--example-method patchmatch"), 2, {"--example-method", "patchmatch"});
  expectOneLineError(run(in + ex + "--example-levels 20"), 2, {"--example-levels"});
  expectOneLineError(run(in + ex + "--example-neighbourhood 4"), 2, {"--example-neighbourhood"});
  expectOneLineError(run(in + ex + "--kappa-near 40"), 2, {"--kappa-near"});
  expectOneLineError(run(in + ex + "--shading none"), 2, {"--shading-example", "none"});
  // A file that is no image, and an A of another size than A′: exit 1 or 2, named.
  std::ofstream(dir_ / "garbage.png") << "not a png at all";
  expectOneLineError(run(in + "--shading-example garbage.png"), 1, {"garbage.png"});
  expectOneLineError(run(in + ex + "--example-source " + quote(style("stylit-sphere-source.png"))), 1,
                     {"same size"});
  EXPECT_FALSE(fs::exists(dir_ / "a.png"));
}
