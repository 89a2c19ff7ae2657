// readPhotograph: what it reads (pixels of PNG, TIFF, JPEG; grey, alpha,
// orientation) and one-line InputErrors naming the file for what it cannot;
// resizePhotograph's sizes.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "photic/core/error.h"
#include "photic/photo/photograph.h"
#include "support/temp_dir.h"
#include "synthetic.h"

namespace fs = std::filesystem;
using namespace photic;

namespace {

struct TempDir : photic::testing::TempDir {
  TempDir() : photic::testing::TempDir("photic-photo-test") {}
};

// Writes width × height pixels of `channels` samples through OpenImageIO
// (the format from the extension), with extra attributes.
void writeImage(const fs::path& path, int width, int height, int channels, const std::vector<std::uint8_t>& samples,
                int orientation = 1) {
  auto out = OIIO::ImageOutput::create(path.string());
  ASSERT_TRUE(out) << OIIO::geterror();
  OIIO::ImageSpec spec(width, height, channels, OIIO::TypeDesc::UINT8);
  if (channels == 2 || channels == 4) spec.alpha_channel = channels - 1;
  spec.attribute("oiio:UnassociatedAlpha", 1);
  if (orientation != 1) spec.attribute("Orientation", orientation);
  ASSERT_TRUE(out->open(path.string(), spec)) << out->geterror();
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, samples.data())) << out->geterror();
  ASSERT_TRUE(out->close());
}

std::vector<std::uint8_t> gradientSamples(int width, int height, int channels) {
  std::vector<std::uint8_t> s(std::size_t(width) * std::size_t(height) * std::size_t(channels));
  for (std::size_t i = 0; i < s.size(); ++i) s[i] = std::uint8_t((i * 37 + i / 7) % 256);
  return s;
}

void writeText(const fs::path& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

// CRC-32 (ISO-HDLC, as PNG chunks carry it) of the bytes.
std::uint32_t crc32(const std::string& bytes) {
  std::uint32_t c = 0xFFFFFFFFu;
  for (unsigned char b : bytes) {
    c ^= b;
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
  }
  return ~c;
}

std::string bigEndian(std::uint32_t v) {
  return {char(v >> 24), char((v >> 16) & 0xFF), char((v >> 8) & 0xFF), char(v & 0xFF)};
}

// A PNG that claims width × height RGB pixels and holds none (an empty
// IDAT chunk: the decoder reads the header up to it).
std::string pngHeader(std::uint32_t width, std::uint32_t height) {
  const std::string ihdr = "IHDR" + bigEndian(width) + bigEndian(height) + std::string("\x08\x02\x00\x00\x00", 5);
  return std::string("\x89PNG\r\n\x1a\n", 8) + bigEndian(13) + ihdr + bigEndian(crc32(ihdr)) + bigEndian(0) + "IDAT" +
         bigEndian(crc32("IDAT")) + bigEndian(0) + "IEND" + bigEndian(crc32("IEND"));
}

// readPhotograph(path) throws InputError, one line, starting with the path
// and containing `problem`.
void expectInputError(const fs::path& path, const std::string& problem) {
  try {
    readPhotograph(path.string());
    FAIL() << "expected InputError for " << path;
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(path.string() + ": ", 0), 0u) << what;
    EXPECT_NE(what.find(problem), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
}

TEST(ReadPhotograph, RgbaPngReadsBackExactly) {
  TempDir dir;
  const std::vector<std::uint8_t> samples = gradientSamples(7, 5, 4);
  writeImage(dir.path / "a.png", 7, 5, 4, samples);
  const RasterImage image = readPhotograph((dir.path / "a.png").string());
  EXPECT_EQ(image.width, 7);
  EXPECT_EQ(image.height, 5);
  EXPECT_EQ(image.rgba, samples);
}

TEST(ReadPhotograph, GreyIsSpreadToRgbAndMissingAlphaIsOpaque) {
  TempDir dir;
  const std::vector<std::uint8_t> grey = gradientSamples(6, 4, 1);
  writeImage(dir.path / "grey.tif", 6, 4, 1, grey);
  const RasterImage image = readPhotograph((dir.path / "grey.tif").string());
  ASSERT_EQ(image.rgba.size(), grey.size() * 4);
  for (std::size_t i = 0; i < grey.size(); ++i) {
    for (int k = 0; k < 3; ++k) EXPECT_EQ(image.rgba[4 * i + std::size_t(k)], grey[i]);
    EXPECT_EQ(image.rgba[4 * i + 3], 255);
  }
  const std::vector<std::uint8_t> greyAlpha = gradientSamples(6, 4, 2);
  writeImage(dir.path / "ga.png", 6, 4, 2, greyAlpha);
  const RasterImage ga = readPhotograph((dir.path / "ga.png").string());
  for (std::size_t i = 0; i < 24; ++i) {
    EXPECT_EQ(ga.rgba[4 * i + 1], greyAlpha[2 * i]);
    EXPECT_EQ(ga.rgba[4 * i + 3], greyAlpha[2 * i + 1]);
  }
}

TEST(ReadPhotograph, JpegReadsCloseToWhatWasWritten) {
  TempDir dir;
  std::vector<std::uint8_t> flat(std::size_t(32) * 16 * 3);
  for (std::size_t i = 0; i < flat.size(); ++i) flat[i] = i % 3 == 0 ? 200 : (i % 3 == 1 ? 120 : 40);
  writeImage(dir.path / "flat.jpg", 32, 16, 3, flat);
  const RasterImage image = readPhotograph((dir.path / "flat.jpg").string());
  ASSERT_EQ(image.width, 32);
  ASSERT_EQ(image.height, 16);
  for (std::size_t i = 0; i < 32 * 16; ++i) {
    EXPECT_NEAR(image.rgba[4 * i], 200, 4);
    EXPECT_NEAR(image.rgba[4 * i + 1], 120, 4);
    EXPECT_NEAR(image.rgba[4 * i + 2], 40, 4);
  }
}

// Orientation 6: the stored picture is shown turned 90° clockwise, so a
// 3 × 2 file reads as 2 × 3 with the stored bottom-left pixel top-left.
TEST(ReadPhotograph, OrientationTurnsThePictureUpright) {
  TempDir dir;
  std::vector<std::uint8_t> grey{1, 2, 3, 4, 5, 6};  // rows (1 2 3), (4 5 6)
  writeImage(dir.path / "turned.tif", 3, 2, 1, grey, 6);
  const RasterImage image = readPhotograph((dir.path / "turned.tif").string());
  ASSERT_EQ(image.width, 2);
  ASSERT_EQ(image.height, 3);
  const std::vector<int> expected{4, 1, 5, 2, 6, 3};  // rows (4 1), (5 2), (6 3)
  for (std::size_t i = 0; i < 6; ++i) EXPECT_EQ(image.rgba[4 * i], expected[i]) << i;
}

TEST(ReadPhotograph, BadFilesThrowInputErrorNamingTheFile) {
  TempDir dir;
  expectInputError(dir.path / "missing.png", "no such file");
  expectInputError(dir.path, "folder");
  writeText(dir.path / "empty.png", "");
  expectInputError(dir.path / "empty.png", "empty file");
  writeText(dir.path / "text.png", "this is not a picture\n");
  expectInputError(dir.path / "text.png", "not an image file");
  writeText(dir.path / "noise.xyz", std::string(300, 'q'));
  expectInputError(dir.path / "noise.xyz", "not an image file");

  // 20000 × 20000 = 4 · 10^8 pixels: refused before anything is decoded.
  writeText(dir.path / "huge.png", pngHeader(20000, 20000));
  expectInputError(dir.path / "huge.png", "image too large");

  // A valid PNG and JPEG cut short: refused, not read as a half-grey picture.
  RasterImage scene = photic::testing::shapesScene(0.5);
  photic::testing::addNoise(scene, 0.2, 1);
  writeImage(dir.path / "whole.png", scene.width, scene.height, 4, scene.rgba);
  std::vector<std::uint8_t> rgb;
  for (std::size_t i = 0; i < scene.rgba.size(); ++i)
    if (i % 4 != 3) rgb.push_back(scene.rgba[i]);
  writeImage(dir.path / "whole.jpg", scene.width, scene.height, 3, rgb);
  const std::pair<const char*, const char*> cuts[] = {{"whole.png", "truncated PNG file"},
                                                      {"whole.jpg", "damaged image data"}};
  for (const auto& [name, problem] : cuts) {
    std::ifstream in(dir.path / name, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ASSERT_GT(bytes.size(), 1000u);
    const fs::path cut = dir.path / (std::string("cut-") + name);
    writeText(cut, bytes.substr(0, bytes.size() / 2));
    expectInputError(cut, problem);
  }
  EXPECT_NO_THROW(readPhotograph((dir.path / "whole.png").string()));
  EXPECT_NO_THROW(readPhotograph((dir.path / "whole.jpg").string()));
}

TEST(ResizePhotograph, KeepsTheAspectRatioAndFlatColour) {
  const RasterImage flat = photic::testing::flatImage(300, 200, 0.4);
  for (int width : {150, 301, 1024}) {
    const RasterImage r = resizePhotograph(flat, width);
    EXPECT_EQ(r.width, width);
    EXPECT_EQ(r.height, int(std::lround(200.0 * width / 300)));
    ASSERT_EQ(r.rgba.size(), std::size_t(r.width) * std::size_t(r.height) * 4);
    for (std::size_t i = 0; i < r.rgba.size(); ++i) EXPECT_EQ(r.rgba[i], flat.rgba[i % 4]);
  }
  EXPECT_EQ(resizePhotograph(flat, 300).rgba, flat.rgba);
  EXPECT_THROW(resizePhotograph(flat, 0), ParameterError);
  EXPECT_THROW(resizePhotograph(photic::testing::flatImage(1, 60000, 0.5), 65536), ParameterError);  // 3.9e9 px
  EXPECT_THROW(resizePhotograph(RasterImage{}, 10), ParameterError);
}

}  // namespace
