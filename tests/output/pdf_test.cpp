// The PDF writer: a page of the drawing's size at the given resolution,
// vector paths with images only for pictures, the same bytes every time, and
// atomic writes that leave nothing behind on failure.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "output_support.h"
#include "photic/core/error.h"
#include "photic/output/writers.h"
#include "support/shell.h"
#include "support/temp_dir.h"

namespace fs = std::filesystem;
using namespace photic;
using photic::testing::circleContour;
using photic::testing::countOf;
using photic::testing::mediaBox;
using photic::testing::readFile;

namespace {

struct TempDir : photic::testing::TempDir {
  TempDir() : photic::testing::TempDir("photic-pdf-test") {}
};

// Translucent dashed lines, a closed polyline and translucent filled shapes
// (a ring): everything a vector page holds.
Drawing vectorDrawing(int width, int height) {
  Drawing d;
  d.width = width;
  d.height = height;
  DrawingLayer lines;
  lines.name = "pel";
  lines.style.width = 3;
  lines.style.opacity = 0.7;
  lines.style.dashed = true;
  lines.polylines.push_back({{{10, 10}, {width - 10.0, height - 10.0}}, false});
  lines.polylines.push_back({{{20, 30}, {60, 30}, {40, 70}}, true, 0.5, "#ff0000"});
  DrawingLayer strokes;
  strokes.name = "strokes";
  FilledShape ring;
  const Vec2 centre{width / 2.0, height / 2.0};
  ring.contours = {circleContour(centre, 30), circleContour(centre, 12, false)};
  ring.opacity = 0.6;
  strokes.shapes.push_back(ring);
  d.layers = {lines, strokes};
  return d;
}

RasterImage opaqueImage(int w, int h) {
  RasterImage img;
  img.width = w;
  img.height = h;
  for (int i = 0; i < w * h; ++i)
    img.rgba.insert(img.rgba.end(),
                    {static_cast<std::uint8_t>(i % 256), 90, static_cast<std::uint8_t>(i / 7 % 256), 255});
  return img;
}

}  // namespace

TEST(Pdf, PageIsTheDrawingAtItsPrintSize) {
  struct Case {
    int width, height;
    double dpi;
  };
  for (const Case c : {Case{2048, 2048, 300}, {1024, 768, 96}, {640, 480, 72}, {333, 1000, 7}, {64, 48, 600}}) {
    const std::string pdf = pdfDocument(vectorDrawing(c.width, c.height), c.dpi, Background::White);
    EXPECT_EQ(pdf.rfind("%PDF-", 0), 0u);
    EXPECT_EQ(countOf(pdf, "/Type /Page\n") + countOf(pdf, "/Type /Page "), 1u);
    const std::vector<double> box = mediaBox(pdf);
    ASSERT_EQ(box.size(), 4u) << c.width << "x" << c.height << " at " << c.dpi;
    EXPECT_EQ(box[0], 0);
    EXPECT_EQ(box[1], 0);
    // Points are 1/72 in; cairo prints six decimals.
    EXPECT_NEAR(box[2], c.width * 72 / c.dpi, 1e-6 + 1e-9 * c.width * 72 / c.dpi) << c.width << " at " << c.dpi;
    EXPECT_NEAR(box[3], c.height * 72 / c.dpi, 1e-6 + 1e-9 * c.height * 72 / c.dpi) << c.height << " at " << c.dpi;
  }
  // --dpi 300 of a 2048 px drawing: a 6.83 in page.
  EXPECT_NEAR(mediaBox(pdfDocument(vectorDrawing(2048, 2048), 300, Background::White))[2] / 72, 6.8267, 1e-4);
}

TEST(Pdf, SameDrawingGivesTheSameBytesWithNoCreationDate) {
  const Drawing d = vectorDrawing(256, 200);
  const std::string a = pdfDocument(d, 150, Background::White);
  EXPECT_EQ(a, pdfDocument(d, 150, Background::White));
  EXPECT_EQ(a.find("/CreationDate"), std::string::npos);
  EXPECT_NE(a, pdfDocument(d, 150, Background::Transparent));  // no white page rectangle
  TempDir dir;
  writePdf(d, (dir.path / "a.pdf").string(), 150, Background::White);
  writePdf(d, (dir.path / "b.pdf").string(), 150, Background::White);
  EXPECT_EQ(readFile(dir.path / "a.pdf"), a);
  EXPECT_EQ(readFile(dir.path / "b.pdf"), a);
}

TEST(Pdf, LinesAndShapesAreVectorOnlyPicturesAreImages) {
  Drawing d = vectorDrawing(128, 128);
  // Translucent fills, dashes and per-line colours must not make cairo fall
  // back to a rasterised page.
  EXPECT_EQ(countOf(pdfDocument(d, 96, Background::White), "/Subtype /Image"), 0u);
  EXPECT_EQ(countOf(pdfDocument(d, 96, Background::Transparent), "/Subtype /Image"), 0u);
  d.underlay = opaqueImage(128, 128);
  EXPECT_GE(countOf(pdfDocument(d, 96, Background::White), "/Subtype /Image"), 1u);
  d.underlay.reset();
  d.paper = std::make_shared<const RasterImage>(opaqueImage(64, 64));
  EXPECT_GE(countOf(pdfDocument(d, 96, Background::White), "/Subtype /Image"), 1u);
  d.paper.reset();
  d.layers[1].media = std::make_shared<const RasterImage>(opaqueImage(128, 128));
  EXPECT_GE(countOf(pdfDocument(d, 96, Background::White), "/Subtype /Image"), 1u);
}

TEST(Pdf, BadResolutionOrDrawingThrowsParameterError) {
  const Drawing d = vectorDrawing(64, 64);
  for (const double dpi : {0.0, -300.0, std::nan(""), HUGE_VAL, 1e-320, 1e300, 1e-300}) {
    try {
      pdfDocument(d, dpi, Background::White);
      ADD_FAILURE() << "dpi " << dpi << " accepted";
    } catch (const ParameterError& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find("dpi"), std::string::npos) << message;
      EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
  }
  Drawing bad = d;
  bad.layers[0].style.color = "#12";
  EXPECT_THROW(pdfDocument(bad, 96, Background::White), ParameterError);
}

TEST(Pdf, PageSidesStayWithinWhatReadersAccept) {
  // 3 .. 14400 points a side: at 96 dpi (0.75 pt a pixel) 4 .. 19200 px.
  Drawing d;
  for (const auto [side, dpi, ok] : {std::tuple{4, 96.0, true}, {3, 96.0, false}, {19200, 96.0, true},
                                     {19201, 96.0, false}, {32768, 96.0, false}, {32768, 164.0, true}}) {
    d.width = side;
    d.height = 100;
    if (ok) {
      EXPECT_NO_THROW(validatePdfPage(side, 100, dpi)) << side << " at " << dpi;
      EXPECT_NEAR(mediaBox(pdfDocument(d, dpi, Background::Transparent))[2], side * 72 / dpi, 1e-6);
    } else {
      EXPECT_THROW(validatePdfPage(side, 100, dpi), ParameterError) << side << " at " << dpi;
      EXPECT_THROW(pdfDocument(d, dpi, Background::Transparent), ParameterError) << side << " at " << dpi;
    }
  }
  try {
    validatePdfPage(32768, 32768, 96);
  } catch (const ParameterError& e) {
    EXPECT_EQ(std::string(e.what()),
              "PDF page of 32768x32768 px at 96 dpi would be 24576x24576 points; each side must be 3..14400 points "
              "(1/24 in to 200 in), the page sizes PDF readers accept");
  }
}

TEST(Pdf, MissingFolderThrowsAndLeavesNoFile) {
  TempDir dir;
  photic::testing::expectMissingFolderFails(dir, "out.pdf", [](const std::string& target) {
    writePdf(vectorDrawing(64, 64), target, 300, Background::White);
  });
}

TEST(Pdf, FailedWriteLeavesTheTargetAndNoPartialFile) {
  TempDir dir;
  const std::string target = (dir.path / "out.pdf").string();
  writePdf(vectorDrawing(64, 64), target, 300, Background::White);
  const std::string good = readFile(target);
  Drawing bad = vectorDrawing(64, 64);
  bad.layers[1].shapes[0].opacity = 2;
  EXPECT_THROW(writePdf(bad, target, 300, Background::White), ParameterError);
  EXPECT_THROW(writePdf(vectorDrawing(64, 64), target, 0, Background::White), ParameterError);
  EXPECT_EQ(readFile(target), good);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.pdf"});
  // A new target that fails is never created.
  EXPECT_THROW(writePdf(bad, (dir.path / "new.pdf").string(), 300, Background::White), ParameterError);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.pdf"});
}
