// The line-type table (lines/extract.h, LineTypeInfo): one row per type, and
// every reader takes what a type is from it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <string>

#include "photic/lines/extract.h"
#include "photic/scene/Scene.h"
#include "photic/scene/comparison.h"

using namespace photic;

TEST(LineTypeTable, OneRowPerTypeWithAUniqueNameThatParsesBack) {
  std::set<int> types;
  std::set<std::string> names, labels;
  for (const LineTypeInfo& info : lineTypeTable()) {
    EXPECT_TRUE(types.insert(int(info.type)).second) << info.name;
    EXPECT_TRUE(names.insert(info.name).second) << info.name;
    EXPECT_TRUE(labels.insert(info.label).second) << info.label;
    EXPECT_EQ(toString(info.type), info.name);
    EXPECT_EQ(lineTypeFromString(info.name), info.type);
    EXPECT_EQ(&lineTypeInfo(info.type), &info);
    EXPECT_NE(info.extract, nullptr) << info.name;
    // A trim has its meaning for --help and its unit for the GUI's field.
    EXPECT_EQ(info.trimMeaning != nullptr, info.trimUnit != nullptr) << info.name;
    EXPECT_EQ(hasTrim(info.type), info.trimMeaning != nullptr);
  }
  EXPECT_EQ(int(types.size()), kLineTypeCount);
  EXPECT_EQ(availableLineTypes().size(), lineTypeTable().size());
}

TEST(LineTypeTable, ANewSceneStartsFromEachRow) {
  const Scene scene;
  for (const LineTypeInfo& info : lineTypeTable()) {
    const LineTypeSettings& l = scene.lineType(info.type);
    EXPECT_EQ(l.enabled, info.enabledByDefault) << info.name;
    EXPECT_EQ(l.visible.color, info.color) << info.name;
    EXPECT_EQ(l.visible.width, info.width) << info.name;
    EXPECT_EQ(l.threshold, info.threshold) << info.name;
    EXPECT_EQ(l.trim, info.trim) << info.name;
  }
}

TEST(LineTypeTable, TheComparisonSheetFollowsItsOrderAndLabels) {
  const std::vector<LineType> sheet = comparisonLineTypes();
  int last = -1;
  for (LineType t : sheet) {
    EXPECT_GT(lineTypeInfo(t).sheetOrder, last);
    last = lineTypeInfo(t).sheetOrder;
    EXPECT_EQ(comparisonLabel(t), lineTypeInfo(t).label);
  }
  std::size_t shown = 0;
  for (const LineTypeInfo& info : lineTypeTable()) shown += info.sheetOrder >= 0;
  EXPECT_EQ(sheet.size(), shown);
}

// No switch over LineType outside the table and its extraction functions:
// what a type is lives in its row (issue 8, docs/architecture.md).
TEST(LineTypeTable, NoSwitchOverLineTypesElsewhere) {
  namespace fs = std::filesystem;
  const fs::path root = PHOTIC_SOURCE_DIR;
  const std::regex caseLineType(R"(case\s+LineType::)");
  for (const char* dir : {"src", "include", "app"})
    for (const auto& entry : fs::recursive_directory_iterator(root / dir)) {
      if (!entry.is_regular_file()) continue;
      const std::string ext = entry.path().extension().string();
      if (ext != ".cpp" && ext != ".h") continue;
      if (entry.path() == root / "src/lines/extract.cpp") continue;
      std::ifstream in(entry.path());
      std::string line;
      for (int n = 1; std::getline(in, line); ++n)
        EXPECT_FALSE(std::regex_search(line, caseLineType))
            << fs::relative(entry.path(), root).string() << ":" << n << ": " << line;
    }
}
