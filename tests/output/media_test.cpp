// Media images (SPEC §5.6) and paper: the PNG paints a layer's media instead
// of filling its shapes, composited as straight alpha; the SVG keeps the
// shapes and embeds the media only when asked; paper replaces the flat
// background in every writer.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "output_support.h"
#include "photic/core/error.h"
#include "photic/output/writers.h"

using namespace photic;
using namespace photic::testing;

namespace {

RasterImage uniform(int w, int h, std::uint8_t r, std::uint8_t g, std::uint8_t b, std::uint8_t a) {
  RasterImage img;
  img.width = w;
  img.height = h;
  for (int i = 0; i < w * h; ++i) img.rgba.insert(img.rgba.end(), {r, g, b, a});
  return img;
}

// Columns of 16 px: alpha 0, alpha 255 in (200, 100, 50), then alphas 1..255
// in steps, colour (10, 250, 90).
constexpr int kSize = 64;
RasterImage mediaImage() {
  RasterImage img = uniform(kSize, kSize, 0, 0, 0, 0);
  for (int y = 0; y < kSize; ++y)
    for (int x = 16; x < kSize; ++x) {
      std::uint8_t* p = img.rgba.data() + (static_cast<std::size_t>(y) * kSize + x) * 4;
      if (x < 32) {
        p[0] = 200, p[1] = 100, p[2] = 50, p[3] = 255;
      } else {
        p[0] = 10, p[1] = 250, p[2] = 90;
        p[3] = static_cast<std::uint8_t>(1 + ((x - 32) * kSize + y) % 255);
      }
    }
  return img;
}

// A layer "ink" whose one shape covers the whole drawing, with media.
Drawing inkLayer(std::shared_ptr<const RasterImage> media) {
  Drawing d;
  d.width = d.height = kSize;
  DrawingLayer layer;
  layer.name = "ink";
  FilledShape everything;
  everything.contours.push_back(circleContour({32, 32}, 200));
  layer.shapes.push_back(everything);
  layer.media = std::move(media);
  d.layers.push_back(std::move(layer));
  return d;
}

}  // namespace

TEST(Media, PngPaintsTheImageInsteadOfTheShapes) {
  const auto media = std::make_shared<const RasterImage>(mediaImage());
  const Drawing d = inkLayer(media);
  const RasterImage img = rasterize(d, Background::White);
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const Pixel m = pixelAt(*media, x, y), p = pixelAt(img, x, y);
      ASSERT_EQ(p.a, 255);
      if (m.a == 0) {  // the shape's black fill is not drawn: white shows
        ASSERT_EQ(p.r, 255) << x << "," << y;
        ASSERT_EQ(p.g, 255);
        ASSERT_EQ(p.b, 255);
      } else if (m.a == 255) {
        ASSERT_EQ(p.r, m.r) << x << "," << y;
        ASSERT_EQ(p.g, m.g);
        ASSERT_EQ(p.b, m.b);
      } else {  // straight alpha over white: c·a + 255·(1 − a)
        const double a = m.a / 255.0;
        ASSERT_NEAR(p.r, m.r * a + 255 * (1 - a), 1) << x << "," << y << " alpha " << m.a;
        ASSERT_NEAR(p.g, m.g * a + 255 * (1 - a), 1);
        ASSERT_NEAR(p.b, m.b * a + 255 * (1 - a), 1);
      }
    }
  // Without media the shape fills the drawing black.
  const RasterImage filled = rasterize(inkLayer(nullptr), Background::White);
  EXPECT_EQ(pixelAt(filled, 5, 5).r, 0);
}

TEST(Media, TransparentBackgroundKeepsTheImagesStraightAlpha) {
  const auto media = std::make_shared<const RasterImage>(mediaImage());
  const RasterImage img = rasterize(inkLayer(media), Background::Transparent);
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const Pixel m = pixelAt(*media, x, y), p = pixelAt(img, x, y);
      ASSERT_EQ(p.a, m.a) << x << "," << y;
      if (m.a == 255) ASSERT_EQ(p.g, m.g) << x << "," << y;
      // Premultiplied in between: the colour of a faint pixel is only as
      // exact as c·a/255 rounded to a byte, i.e. ±255/(2a) + 1.
      if (m.a >= 16) ASSERT_NEAR(p.g, m.g, 255.0 / (2 * m.a) + 1) << x << "," << y << " alpha " << m.a;
    }
}

TEST(Media, StretchedOverTheDrawingAtTheLayersOpacity) {
  Drawing d = inkLayer(std::make_shared<const RasterImage>(uniform(16, 16, 0, 0, 255, 255)));
  d.layers[0].style.opacity = 0.5;
  // A line drawn by the same layer, below its media.
  d.layers[0].polylines.push_back({{{0, 32}, {64, 32}}, false});
  d.layers[0].style.width = 4;
  d.layers[0].style.color = "#ff0000";
  const RasterImage img = rasterize(d, Background::White);
  for (const auto [x, y] : {std::pair{0, 0}, {63, 63}, {0, 63}, {40, 10}}) {
    const Pixel p = pixelAt(img, x, y);
    EXPECT_NEAR(p.r, 128, 1) << x << "," << y;
    EXPECT_NEAR(p.g, 128, 1);
    EXPECT_EQ(p.b, 255);
  }
  // Red at 0.5 over white, then blue at 0.5 over that.
  const Pixel line = pixelAt(img, 20, 32);
  EXPECT_NEAR(line.r, 128, 1);
  EXPECT_NEAR(line.g, 64, 1);
  EXPECT_NEAR(line.b, 191, 1);
}

TEST(Media, SvgKeepsTheShapesAndEmbedsTheImageOnlyWhenAsked) {
  const auto media = std::make_shared<const RasterImage>(mediaImage());
  Drawing d = inkLayer(media);
  const std::string plain = svgDocument(d);
  EXPECT_EQ(countOf(plain, "<path "), 1u);
  EXPECT_EQ(countOf(plain, "<image"), 0u);
  EXPECT_EQ(countOf(plain, "xlink"), 0u);

  d.layers[0].mediaInSvg = true;
  d.layers[0].style.opacity = 0.75;
  const std::string svg = svgDocument(d);
  EXPECT_EQ(countOf(svg, "<path "), 1u);
  EXPECT_EQ(countOf(svg, "<image"), 1u);
  // A locked sub-layer of the layer, above its shapes.
  const std::size_t layer = svg.find("inkscape:label=\"ink\""), path = svg.find("<path "),
                    sub = svg.find("inkscape:label=\"ink media\" id=\"layer-ink-media\" sodipodi:insensitive=\"true\"");
  ASSERT_NE(sub, std::string::npos) << svg.substr(0, 2000);
  EXPECT_LT(layer, path);
  EXPECT_LT(path, sub);
  EXPECT_EQ(svg.find("</g>"), svg.find("    </g>\n") + 4);  // the sub-layer closes first, inside
  EXPECT_NE(svg.find("<image x=\"0\" y=\"0\" width=\"64\" height=\"64\" opacity=\"0.750\""), std::string::npos);
  const auto pngs = embeddedPngs(svg);
  ASSERT_EQ(pngs.size(), 1u);
  EXPECT_EQ(pngs[0], encodePng(*media));
}

TEST(Paper, ReplacesTheBackgroundInThePngAndLiesBelowEverythingInTheSvg) {
  RasterImage paper = mediaImage();
  for (std::size_t i = 3; i < paper.rgba.size(); i += 4) paper.rgba[i] = 255;
  Drawing d;
  d.width = d.height = kSize;
  d.paper = std::make_shared<const RasterImage>(paper);
  d.underlay = uniform(kSize, kSize, 0, 0, 0, 0);
  DrawingLayer layer;
  layer.name = "pel";
  layer.polylines.push_back({{{0, 60}, {64, 60}}, false});
  d.layers.push_back(layer);
  for (const Background background : {Background::White, Background::Transparent}) {
    const RasterImage img = rasterize(d, background);
    for (int y = 0; y < 56; ++y)
      for (int x = 0; x < kSize; ++x) {
        const std::size_t i = (static_cast<std::size_t>(y) * kSize + x) * 4;
        for (int c = 0; c < 4; ++c) ASSERT_EQ(img.rgba[i + c], paper.rgba[i + c]) << x << "," << y;
      }
  }
  // Stretched like the underlay: a smaller paper covers every pixel.
  d.paper = std::make_shared<const RasterImage>(uniform(8, 8, 230, 220, 200, 255));
  const RasterImage stretched = rasterize(d, Background::Transparent);
  for (std::size_t i = 0; i < stretched.rgba.size(); i += 4) ASSERT_EQ(stretched.rgba[i + 3], 255);
  EXPECT_EQ(pixelAt(stretched, 0, 0).r, 230);

  const std::string svg = svgDocument(d);
  const std::size_t paperLayer = svg.find("inkscape:label=\"paper\" id=\"layer-paper\" sodipodi:insensitive=\"true\"");
  ASSERT_NE(paperLayer, std::string::npos);
  EXPECT_LT(paperLayer, svg.find("inkscape:label=\"shading\""));
  EXPECT_LT(svg.find("inkscape:label=\"shading\""), svg.find("inkscape:label=\"pel\""));
  const auto pngs = embeddedPngs(svg);
  ASSERT_EQ(pngs.size(), 2u);
  EXPECT_EQ(pngs[0], encodePng(*d.paper));
}

TEST(Media, BadImagesAreRejectedNamingWhere) {
  RasterImage shortMedia = uniform(8, 8, 0, 0, 0, 255);
  shortMedia.rgba.pop_back();
  Drawing d = inkLayer(std::make_shared<const RasterImage>(shortMedia));
  EXPECT_EQ(validationMessage(d), "layer 'ink': media of 8x8 pixels holds 255 bytes instead of 4 per pixel");
  EXPECT_THROW(rasterize(d, Background::White), ParameterError);
  d.layers[0].media = std::make_shared<const RasterImage>(RasterImage{});
  EXPECT_EQ(validationMessage(d), "layer 'ink': media size 0x0: width and height must be at least 1");

  d = inkLayer(nullptr);
  RasterImage paper = uniform(4, 4, 9, 9, 9, 255);
  paper.rgba[(2 * 4 + 3) * 4 + 3] = 254;
  d.paper = std::make_shared<const RasterImage>(paper);
  EXPECT_EQ(validationMessage(d), "paper pixel (3, 2) has alpha 254: the paper must be opaque (alpha 255)");
  EXPECT_THROW(svgDocument(d), ParameterError);
  paper.rgba.resize(12);
  d.paper = std::make_shared<const RasterImage>(paper);
  EXPECT_EQ(validationMessage(d), "paper of 4x4 pixels holds 12 bytes instead of 4 per pixel");
}
