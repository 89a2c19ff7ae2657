// The comparison sheet's compositing: grid geometry, where panels and labels
// land, and the errors for bad input.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "photic/core/error.h"
#include "photic/output/sheet.h"

using namespace photic;
using ::testing::HasSubstr;

namespace {

using Colour = std::array<std::uint8_t, 4>;

RasterImage solid(int w, int h, Colour c) {
  RasterImage img;
  img.width = w;
  img.height = h;
  for (int i = 0; i < w * h; ++i) img.rgba.insert(img.rgba.end(), c.begin(), c.end());
  return img;
}

Colour at(const RasterImage& img, int x, int y) {
  const std::size_t i = (static_cast<std::size_t>(y) * img.width + x) * 4;
  return {img.rgba[i], img.rgba[i + 1], img.rgba[i + 2], img.rgba[i + 3]};
}

constexpr Colour kWhite{255, 255, 255, 255};

// Text is #333333 anti-aliased: a pixel darker than mid-grey is ink.
bool dark(Colour c) { return c[0] < 128 && c[1] < 128 && c[2] < 128; }

struct Ink {
  int count = 0;
  int minX = 1 << 30, maxX = -1, minY = 1 << 30, maxY = -1;
};

Ink inkIn(const RasterImage& img, SheetLayout::Rect r) {
  Ink ink;
  for (int y = r.y; y < r.y + r.height; ++y)
    for (int x = r.x; x < r.x + r.width; ++x)
      if (dark(at(img, x, y))) {
        ++ink.count;
        ink.minX = std::min(ink.minX, x);
        ink.maxX = std::max(ink.maxX, x);
        ink.minY = std::min(ink.minY, y);
        ink.maxY = std::max(ink.maxY, y);
      }
  return ink;
}

SheetStyle testStyle() {
  SheetStyle s;
  s.margin = 10;
  s.gutter = 6;
  return s;
}

std::vector<SheetPanel> colouredPanels(int n, int w, int h, bool labelled) {
  std::vector<SheetPanel> panels;
  for (int k = 0; k < n; ++k) {
    // Distinct, light colours (never "dark", so labels can be told apart).
    const Colour c{static_cast<std::uint8_t>(140 + 20 * k), static_cast<std::uint8_t>(250 - 15 * k),
                   static_cast<std::uint8_t>(160 + 9 * k), 255};
    panels.push_back({solid(w, h, c), labelled ? "panel " + std::to_string(k) : "", ""});
  }
  return panels;
}

}  // namespace

TEST(SheetLayout, SizeIsColumnsTimesCellPlusGuttersAndMargins) {
  const auto panels = colouredPanels(5, 40, 30, true);
  const SheetLayout l = sheetLayout(panels, 3, testStyle());
  EXPECT_EQ(l.columns, 3);
  EXPECT_EQ(l.rows, 2);
  EXPECT_EQ(l.cellWidth, 40);
  EXPECT_EQ(l.cellHeight, 30);
  EXPECT_EQ(l.fontSize, 12);     // 30 / 24 rounds to 1, below the 12 px minimum
  EXPECT_EQ(l.labelHeight, 24);  // two text sizes
  EXPECT_EQ(l.width, 2 * 10 + 3 * 40 + 2 * 6);
  EXPECT_EQ(l.height, 2 * 10 + 2 * (30 + 24) + 6);
  const RasterImage sheet = composeSheet(panels, 3, testStyle());
  EXPECT_EQ(sheet.width, l.width);
  EXPECT_EQ(sheet.height, l.height);
  EXPECT_EQ(sheet.rgba.size(), static_cast<std::size_t>(sheet.width) * sheet.height * 4);
}

TEST(SheetLayout, LabelSizeFollowsThePanelHeight) {
  std::vector<SheetPanel> panels{{solid(10, 480, kWhite), "x", ""}};
  EXPECT_EQ(sheetLayout(panels, 0).fontSize, 20);  // 480 / 24
  EXPECT_EQ(sheetLayout(panels, 0).labelHeight, 40);
  panels[0].label.clear();
  EXPECT_EQ(sheetLayout(panels, 0).labelHeight, 0);  // no labels, no strips
}

TEST(SheetLayout, AutomaticColumnsGiveANearSquareGrid) {
  const std::pair<int, int> expected[] = {{1, 1}, {2, 2}, {3, 2}, {4, 2}, {5, 3}, {9, 3}, {10, 4}, {14, 4}, {17, 5}};
  for (auto [n, columns] : expected) {
    const SheetLayout l = sheetLayout(colouredPanels(n, 8, 8, false), 0);
    EXPECT_EQ(l.columns, columns) << n << " panels";
    EXPECT_EQ(l.rows, (n + columns - 1) / columns) << n << " panels";
  }
  // More columns than panels would only add empty columns.
  EXPECT_EQ(sheetLayout(colouredPanels(3, 8, 8, false), 7).columns, 3);
}

TEST(ComposeSheet, EachPanelLandsInItsCellRowMajor) {
  const auto panels = colouredPanels(5, 40, 30, true);
  const RasterImage sheet = composeSheet(panels, 3, testStyle());
  for (int k = 0; k < 5; ++k) {
    const int col = k % 3, row = k / 3;
    const int x0 = 10 + col * (40 + 6), y0 = 10 + row * (30 + 24 + 6);
    const Colour want = at(panels[k].image, 0, 0);
    // Centre and the four corners of the panel: exactly the panel's colour.
    for (auto [dx, dy] : {std::pair{20, 15}, {0, 0}, {39, 0}, {0, 29}, {39, 29}})
      EXPECT_EQ(at(sheet, x0 + dx, y0 + dy), want) << "panel " << k << " at +" << dx << ",+" << dy;
    // Just outside it: the margin or gutter on the left and above.
    EXPECT_EQ(at(sheet, x0 - 1, y0 + 15), kWhite) << "panel " << k;
    EXPECT_EQ(at(sheet, x0 + 20, y0 - 1), kWhite) << "panel " << k;
  }
  // The sixth cell has no panel.
  EXPECT_EQ(at(sheet, 10 + 2 * 46 + 20, 10 + 60 + 15), kWhite);
}

TEST(ComposeSheet, SmallerPanelsAreCentredInTheLargestCell) {
  std::vector<SheetPanel> panels{{solid(40, 30, {200, 0, 0, 255}), "", ""}, {solid(20, 10, {0, 200, 0, 255}), "", ""}};
  SheetStyle style = testStyle();
  const RasterImage sheet = composeSheet(panels, 2, style);
  ASSERT_EQ(sheet.width, 2 * 10 + 2 * 40 + 6);
  ASSERT_EQ(sheet.height, 2 * 10 + 30);
  const int cellX = 10 + 46, cellY = 10;
  EXPECT_EQ(at(sheet, cellX + 10, cellY + 10), (Colour{0, 200, 0, 255}));
  EXPECT_EQ(at(sheet, cellX + 29, cellY + 19), (Colour{0, 200, 0, 255}));
  EXPECT_EQ(at(sheet, cellX + 9, cellY + 15), kWhite);
  EXPECT_EQ(at(sheet, cellX + 30, cellY + 15), kWhite);
  EXPECT_EQ(at(sheet, cellX + 15, cellY + 9), kWhite);
  EXPECT_EQ(at(sheet, cellX + 15, cellY + 20), kWhite);
}

TEST(ComposeSheet, LabelsInkTheStripUnderThePanelCentred) {
  std::vector<SheetPanel> panels{{solid(200, 120, kWhite), "suggestive contours", ""},
                                 {solid(200, 120, kWhite), "PEL", ""}};
  const SheetLayout l = sheetLayout(panels, 2, testStyle());
  const RasterImage sheet = composeSheet(panels, 2, testStyle());
  for (int k = 0; k < 2; ++k) {
    const SheetLayout::Rect strip = l.label(k), cell = l.cell(k);
    EXPECT_EQ(strip.y, cell.y + cell.height);  // below the panel
    const Ink ink = inkIn(sheet, strip);
    EXPECT_GT(ink.count, 20) << "label " << k;
    EXPECT_EQ(inkIn(sheet, cell).count, 0) << "label ink inside panel " << k;
    // Centred both ways (within two pixels: glyph side bearings).
    EXPECT_NEAR((ink.minX + ink.maxX) / 2.0, strip.x + strip.width / 2.0, 2.0) << "label " << k;
    EXPECT_NEAR((ink.minY + ink.maxY) / 2.0, strip.y + strip.height / 2.0, 3.0) << "label " << k;
    // Text of about the label size: cap height is ~0.7 of it.
    EXPECT_GE(ink.maxY - ink.minY + 1, l.fontSize / 2) << "label " << k;
  }
  // The longer label is the wider one: the text really is the label's.
  EXPECT_GT(inkIn(sheet, l.label(0)).maxX - inkIn(sheet, l.label(0)).minX,
            2 * (inkIn(sheet, l.label(1)).maxX - inkIn(sheet, l.label(1)).minX));
  // Nothing outside the cells and strips: margins and gutter stay clean.
  EXPECT_EQ(inkIn(sheet, {0, 0, sheet.width, 10}).count, 0);
  EXPECT_EQ(inkIn(sheet, {210, 0, 6, sheet.height}).count, 0);
}

TEST(ComposeSheet, LabelsAboveMoveThePanelDown) {
  std::vector<SheetPanel> panels{{solid(100, 60, {30, 30, 200, 255}), "ridges", ""}};
  SheetStyle style = testStyle();
  style.placement = LabelPlacement::Above;
  const SheetLayout l = sheetLayout(panels, 1, style);
  EXPECT_EQ(l.label(0).y, 10);
  EXPECT_EQ(l.cell(0).y, 10 + l.labelHeight);
  const RasterImage sheet = composeSheet(panels, 1, style);
  EXPECT_EQ(at(sheet, 10, 10 + l.labelHeight), (Colour{30, 30, 200, 255}));
  EXPECT_EQ(at(sheet, 10, 10 + l.labelHeight - 1), kWhite);
  EXPECT_GT(inkIn(sheet, l.label(0)).count, 10);
  EXPECT_EQ(inkIn(sheet, {0, l.cell(0).y + 60, sheet.width, sheet.height - l.cell(0).y - 60}).count, 0);
}

TEST(ComposeSheet, ALongLabelStaysInsideItsCell) {
  std::vector<SheetPanel> panels{
      {solid(60, 40, kWhite), "a label far too long to fit under a sixty pixel panel at all", ""},
      {solid(60, 40, kWhite), "b", ""}};
  const SheetLayout l = sheetLayout(panels, 2, testStyle());
  const RasterImage sheet = composeSheet(panels, 2, testStyle());
  const Ink ink = inkIn(sheet, {0, l.label(0).y, sheet.width, l.labelHeight});
  EXPECT_GT(ink.count, 20);
  const Ink first = inkIn(sheet, l.label(0));
  EXPECT_GE(first.minX, l.label(0).x);
  EXPECT_LT(first.maxX, l.label(0).x + l.cellWidth);
  // No ink in the gutter between the two strips.
  EXPECT_EQ(inkIn(sheet, {l.label(0).x + l.cellWidth, l.label(0).y, l.gutter, l.labelHeight}).count, 0);
}

TEST(ComposeSheet, NotesAreDrawnOverThePanel) {
  std::vector<SheetPanel> panels{{solid(200, 150, kWhite), "creases", "failed: crease angle 200 is outside (0, 180)"}};
  const SheetLayout l = sheetLayout(panels, 1, testStyle());
  const RasterImage sheet = composeSheet(panels, 1, testStyle());
  const Ink ink = inkIn(sheet, l.cell(0));
  EXPECT_GT(ink.count, 40);
  EXPECT_NEAR((ink.minY + ink.maxY) / 2.0, l.cell(0).y + 75, 15);  // about the panel's middle
  EXPECT_GE(ink.minX, l.cell(0).x);
  EXPECT_LT(ink.maxX, l.cell(0).x + 200);
}

TEST(ComposeSheet, TransparentPixelsShowTheBackgroundAndTheSheetIsOpaque) {
  RasterImage img = solid(4, 4, {255, 0, 0, 0});
  img.rgba[3] = 255;                                   // pixel (0,0) opaque red
  img.rgba[4 * 1 + 3] = 128;                           // pixel (1,0) half red
  SheetStyle style;
  style.margin = 2;
  style.gutter = 0;
  style.background = "#0000ff";
  const RasterImage sheet = composeSheet({{img, "", ""}}, 0, style);
  ASSERT_EQ(sheet.width, 8);
  EXPECT_EQ(at(sheet, 2, 2), (Colour{255, 0, 0, 255}));
  EXPECT_EQ(at(sheet, 3, 2), (Colour{128, 0, 127, 255}));
  EXPECT_EQ(at(sheet, 4, 2), (Colour{0, 0, 255, 255}));
  EXPECT_EQ(at(sheet, 0, 0), (Colour{0, 0, 255, 255}));
  for (std::size_t i = 3; i < sheet.rgba.size(); i += 4) ASSERT_EQ(sheet.rgba[i], 255);
}

TEST(ComposeSheet, BadInputIsAParameterError) {
  const auto expectError = [](const std::vector<SheetPanel>& panels, int columns, const SheetStyle& style,
                              const std::string& fragment) {
    try {
      composeSheet(panels, columns, style);
      ADD_FAILURE() << "no error for: " << fragment;
    } catch (const ParameterError& e) {
      EXPECT_THAT(e.what(), HasSubstr(fragment));
    }
  };
  const auto good = colouredPanels(2, 8, 8, true);
  expectError({}, 0, {}, "no panels");
  expectError(good, -1, {}, "columns must be >= 0");
  auto shortData = good;
  shortData[1].image.rgba.pop_back();
  expectError(shortData, 0, {}, "sheet panel 2 (\"panel 1\")");
  expectError(shortData, 0, {}, "bytes instead of 4 per pixel");
  auto empty = good;
  empty[0].image = RasterImage{};
  expectError(empty, 0, {}, "sheet panel 1");
  SheetStyle style;
  style.margin = -1;
  expectError(good, 0, style, "margin");
  style = {};
  style.textColor = "grey";
  expectError(good, 0, style, "grey");
  // 2 × 9000 pixels wide: over the writers' limit.
  expectError({{solid(9000, 1, kWhite), "", ""}, {solid(9000, 1, kWhite), "", ""}}, 2, {}, "<= 16384");
}
