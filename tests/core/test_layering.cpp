// The layering rule of docs/architecture.md ("Stage order"): a stage's files
// (src/<stage>/, include/photic/<stage>/) include only their own stage and
// the stages before it, and a stage's private headers (src/<stage>/*.h) are
// its own, except core's, which every stage shares. The order is read from
// the doc itself, so the rule and its statement cannot drift apart.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {
namespace fs = std::filesystem;

const fs::path kRoot = PHOTIC_SOURCE_DIR;

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The backquoted names on the line of the doc that starts with "Stage order:".
std::vector<std::string> parseStageOrder(const std::string& doc) {
  std::istringstream lines(doc);
  std::string line;
  while (std::getline(lines, line)) {
    if (line.rfind("Stage order:", 0) != 0) continue;
    std::vector<std::string> order;
    static const std::regex name("`([a-z_]+)`");
    for (std::sregex_iterator m(line.begin(), line.end(), name), end; m != end; ++m) order.push_back((*m)[1]);
    return order;
  }
  return {};
}

std::vector<std::string> stageOrderFromDoc() { return parseStageOrder(readText(kRoot / "docs/architecture.md")); }

// The stage a path relative to the repository belongs to, "" for none:
// src/<stage>/… or include/photic/<stage>/….
std::string stageOf(const fs::path& relative) {
  std::vector<std::string> parts;
  for (const auto& p : relative) parts.push_back(p.string());
  if (parts.size() >= 3 && parts[0] == "src") return parts[1];
  if (parts.size() >= 4 && parts[0] == "include" && parts[1] == "photic") return parts[2];
  return "";
}

// What one #include line refers to, when it is a stage's header.
struct StageInclude {
  std::string stage;
  bool privateHeader = false;  // a header of src/<stage>/, not of include/
};

bool resolve(const fs::path& file, const std::string& delimiter, const std::string& target, StageInclude& out) {
  if (target.rfind("photic/", 0) == 0) {  // a public header, "photic/<stage>/…" or <photic/<stage>/…>
    out = {stageOf(fs::path("include") / target), false};
    return !out.stage.empty();
  }
  if (delimiter != "\"") return false;  // a system header
  // A quoted path is looked up next to the including file first.
  const fs::path resolved = (file.parent_path() / target).lexically_normal();
  out = {stageOf(resolved), *resolved.begin() == "src"};
  return !out.stage.empty();
}

// One message per broken rule in `text`, the contents of `file` (relative to
// the repository), naming file and line. `includes` counts the stage
// includes seen, so that a scan that finds none cannot pass unnoticed.
std::vector<std::string> layeringViolations(const std::vector<std::string>& order, const fs::path& file,
                                            const std::string& text, int* includes = nullptr) {
  std::vector<std::string> out;
  const std::string own = stageOf(file);
  const auto rank = [&](const std::string& stage) {
    return int(std::find(order.begin(), order.end(), stage) - order.begin());
  };
  if (own.empty()) return out;
  static const std::regex include(R"(^\s*#\s*include\s*([<"])([^>"]+)[>"])");
  std::istringstream lines(text);
  std::string line;
  for (int number = 1; std::getline(lines, line); ++number) {
    std::smatch m;
    StageInclude target;
    if (!std::regex_search(line, m, include) || !resolve(file, m[1], m[2], target)) continue;
    if (includes) ++*includes;
    const std::string where = file.string() + ":" + std::to_string(number) + ": " + own + " includes \"" +
                              m[2].str() + "\"";
    if (rank(target.stage) == int(order.size()))
      out.push_back(where + " of '" + target.stage + "', a stage missing from the order");
    else if (rank(target.stage) > rank(own))
      out.push_back(where + " of '" + target.stage + "', a later stage");
    else if (target.privateHeader && target.stage != own && target.stage != "core")
      out.push_back(where + ", a private header of '" + target.stage + "' (move what it shares to include/)");
  }
  return out;
}

std::vector<fs::path> stageFiles() {
  std::vector<fs::path> files;
  for (const fs::path top : {kRoot / "src", kRoot / "include/photic"})
    for (const auto& entry : fs::recursive_directory_iterator(top)) {
      const std::string ext = entry.path().extension().string();
      if (entry.is_regular_file() && (ext == ".h" || ext == ".hpp" || ext == ".cpp" || ext == ".inl"))
        files.push_back(entry.path().lexically_relative(kRoot));
    }
  std::sort(files.begin(), files.end());
  return files;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += "\n  " + l;
  return s;
}

TEST(Layering, StageOrderIsReadFromTheArchitectureDoc) {
  const auto order = stageOrderFromDoc();
  ASSERT_FALSE(order.empty()) << "docs/architecture.md has no line starting \"Stage order:\" with `stage` names";
  EXPECT_EQ(std::set<std::string>(order.begin(), order.end()).size(), order.size()) << "a stage is named twice";
  EXPECT_EQ(order.front(), "core");
}

TEST(Layering, EveryStageFolderIsPlacedInTheOrder) {
  const auto order = stageOrderFromDoc();
  std::vector<std::string> missing;
  for (const fs::path top : {kRoot / "src", kRoot / "include/photic"})
    for (const auto& entry : fs::directory_iterator(top)) {
      const std::string name = entry.path().filename().string();
      if (entry.is_directory() && std::find(order.begin(), order.end(), name) == order.end())
        missing.push_back(entry.path().lexically_relative(kRoot).string() + " is not in the stage order");
    }
  EXPECT_TRUE(missing.empty()) << "place every stage in docs/architecture.md's \"Stage order:\" line:"
                               << joined(missing);
}

TEST(Layering, NoStageIncludesALaterStage) {
  const auto order = stageOrderFromDoc();
  ASSERT_FALSE(order.empty());
  std::vector<std::string> all;
  int includes = 0;
  for (const fs::path& file : stageFiles()) {
    const auto v = layeringViolations(order, file, readText(kRoot / file), &includes);
    all.insert(all.end(), v.begin(), v.end());
  }
  // Well over a hundred stage includes exist; finding few means the scan broke.
  EXPECT_GT(includes, 100);
  EXPECT_TRUE(all.empty()) << all.size() << " include(s) break the stage order of docs/architecture.md:"
                           << joined(all);
}

// The scanner itself, on made-up files: each kind of break is caught, and
// what the rule allows is not.
TEST(Layering, ScannerNamesFileAndLineOfEachBreak) {
  const std::vector<std::string> order{"core", "lines", "render", "output"};
  const std::string text =
      "#include \"photic/output/Drawing.h\"\n"  // 1: a later stage
      "#include \"../lines/edge_pass.h\"\n"     // 2: another stage's private header
      "#include \"photic/core/vec.h\"\n"
      "#include \"../core/parallel.h\"\n"
      "#include \"own_internal.h\"\n"
      "#include <photic/lines/LineSet.h>\n"
      "#include <vector>\n"
      "// #include \"photic/output/writers.h\"\n"
      "  #  include \"photic/scene/Scene.h\"\n";  // 9: a stage missing from the order
  int includes = 0;
  const auto v = layeringViolations(order, "src/render/shade.cpp", text, &includes);
  EXPECT_EQ(includes, 7);
  ASSERT_EQ(v.size(), 3u) << joined(v);
  EXPECT_EQ(v[0], "src/render/shade.cpp:1: render includes \"photic/output/Drawing.h\" of 'output', a later stage");
  EXPECT_EQ(v[1].rfind("src/render/shade.cpp:2: render includes \"../lines/edge_pass.h\", a private header", 0), 0u)
      << v[1];
  EXPECT_EQ(v[2].rfind("src/render/shade.cpp:9:", 0), 0u) << v[2];
  // A public header is judged by its own stage, and may include itself.
  EXPECT_TRUE(layeringViolations(order, "include/photic/output/Drawing.h", "#include \"photic/output/x.h\"\n").empty());
  EXPECT_EQ(layeringViolations(order, "include/photic/lines/LineSet.h", "#include \"photic/render/x.h\"\n").size(), 1u);
}

TEST(Layering, StageOrderLineIsParsed) {
  EXPECT_EQ(parseStageOrder("text\nStage order: `core` → `mesh` → `scene`\nStage order: `other`\n"),
            (std::vector<std::string>{"core", "mesh", "scene"}));
  EXPECT_TRUE(parseStageOrder("no order here\n  Stage order: `core`\n").empty());  // must start the line
}

}  // namespace
