// Each reader on tiny files of the known grid (reader_files.h), in each byte
// order and compression its format has: every sample, the spacing, origin
// and axes must come back exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>

#include "photic/core/error.h"
#include "photic/volume/volume.h"
#include "reader_files.h"

namespace photic::test {
namespace {

const std::array<Vec3, 3> kIdentity{Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}};

using RawRead = VolumeFiles;
using MetaImageRead = VolumeFiles;
using VtkImageRead = VolumeFiles;
using VtkLegacyRead = VolumeFiles;
using InrimageRead = VolumeFiles;

// ---- raw ----------------------------------------------------------------------

TEST_F(RawRead, LittleAndBigEndianWithSkippedHeader) {
  RawVolumeHeader h{{kNx, kNy, kNz}, "int16", kSpacing, false, 0};
  const Volume little = readVolume(write("a.raw", pack<std::int16_t>(testValues(), false)), h);
  expectTestVolume(little, kIdentity, Vec3{0, 0, 0});
  EXPECT_EQ(little.sampleType, "int16");
  h.bigEndian = true;
  h.headerBytes = 7;
  h.sampleType = "float64";
  const Volume big = readVolume(write("b.RAW", "HEADER!" + pack<double>(testValues(), true)), h);
  expectTestVolume(big, kIdentity, Vec3{0, 0, 0});
  EXPECT_EQ(big.sampleType, "float64");
}

TEST_F(RawRead, NaNKeptAndDoublesBeyondFloatBecomeInfinite) {
  const RawVolumeHeader h{{3, 1, 1}, "float64", {1, 1, 1}, false, 0};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Volume v = readVolume(write("a.raw", pack<double>({1e300, nan, -1e300}, false)), h);
  EXPECT_EQ(v.values[0], std::numeric_limits<float>::infinity());
  EXPECT_TRUE(std::isnan(v.values[1]));
  EXPECT_EQ(v.values[2], -std::numeric_limits<float>::infinity());
  EXPECT_EQ(valueRange(v).max, 0.0f);  // no finite sample
}

// ---- MetaImage ----------------------------------------------------------------

std::string metaHeader(const std::string& type, const std::string& extra) {
  return "ObjectType = Image\nNDims = 3\nDimSize = 3 4 5\nElementSpacing = 0.5 1.25 2\n"
         "Offset = 10 -20 30\nTransformMatrix = 0 1 0 -1 0 0 0 0 1\nElementNumberOfChannels = 1\n"
         "ElementType = " + type + "\n" + extra;
}

TEST_F(MetaImageRead, LocalBigEndianWithTransformMatrix) {
  const std::string path = write("a.mha", metaHeader("MET_SHORT", "BinaryDataByteOrderMSB = True\nElementDataFile = LOCAL\n") +
                                              pack<std::int16_t>(testValues(), true));
  const Volume v = readVolume(path);
  expectTestVolume(v, kTurned);
  EXPECT_EQ(v.sampleType, "int16");
  EXPECT_EQ(v.path, path);
}

TEST_F(MetaImageRead, SeparateDataFileWithHeaderSizeAndEndOfFileData) {
  write("a.dat", std::string(16, 'x') + pack<float>(testValues(), false));
  expectTestVolume(readVolume(write("a.mhd", metaHeader("MET_FLOAT", "HeaderSize = 16\nElementDataFile = a.dat\n"))), kTurned);
  write("b.dat", std::string(5, 'y') + pack<std::uint16_t>(testValues(), false));
  expectTestVolume(readVolume(write("b.MHD", metaHeader("MET_USHORT", "HeaderSize = -1\nElementDataFile = b.dat\n"))), kTurned);
}

TEST_F(MetaImageRead, CompressedAndAscii) {
  const std::string z = deflateBytes(pack<std::int32_t>(testValues(), false));
  expectTestVolume(readVolume(write("a.mha", metaHeader("MET_INT", "CompressedData = True\nCompressedDataSize = " +
                                                                       std::to_string(z.size()) + "\nElementDataFile = LOCAL\n") + z)),
                   kTurned);
  std::string text;
  for (double v : testValues()) text += std::to_string(int(v)) + " ";
  expectTestVolume(readVolume(write("b.mha", metaHeader("MET_UCHAR", "BinaryData = False\nElementDataFile = LOCAL\n") + text)),
                   kTurned);
}

// ---- VTK XML ImageData ------------------------------------------------------------

std::string repeated(const std::string& s, int n) {
  std::string out;
  while (n-- > 0) out += s;
  return out;
}

// Origin moved back along i, as WholeExtent starts at i = 2.
std::string vtiFile(const std::string& fileAttributes, const std::string& arrayAttributes, const std::string& inlineData,
                    const std::string& appended = "") {
  return "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"1.0\" " + fileAttributes +
         ">\n  <ImageData WholeExtent=\"2 4 0 3 0 4\" Origin=\"10 -21 30\" Spacing=\"0.5 1.25 2\" "
         "Direction=\"0 -1 0 1 0 0 0 0 1\">\n  <Piece Extent=\"2 4 0 3 0 4\">\n"
         "    <PointData Scalars=\"density\">\n      <DataArray type=\"Int32\" Name=\"other\" format=\"ascii\">" +
         repeated("1 ", 60) +
         "</DataArray>\n      <DataArray Name=\"density\" " + arrayAttributes + ">" + inlineData +
         "</DataArray>\n    </PointData>\n    <CellData>\n    </CellData>\n  </Piece>\n  </ImageData>\n" +
         (appended.empty() ? "" : "  <AppendedData encoding=\"" + appended) + "</VTKFile>\n";
}

template <class Word>
std::string words(std::initializer_list<std::uint64_t> w, bool bigEndian) {
  std::vector<double> d(w.begin(), w.end());
  return pack<Word>(d, bigEndian);
}

// VTK's zlib layout: block count, block size, last block size, compressed sizes, blocks.
template <class Word>
std::string zlibBlocks(const std::string& data, std::size_t blockSize, bool bigEndian) {
  std::vector<std::string> blocks;
  for (std::size_t at = 0; at < data.size(); at += blockSize) blocks.push_back(deflateBytes(data.substr(at, blockSize)));
  std::vector<double> header{double(blocks.size()), double(blockSize), double(data.size() % blockSize)};
  for (const std::string& b : blocks) header.push_back(double(b.size()));
  std::string out = pack<Word>(header, bigEndian);
  for (const std::string& b : blocks) out += b;
  return out;
}

TEST_F(VtkImageRead, Ascii) {
  std::string text;
  for (double v : testValues()) text += " " + std::to_string(v);
  const Volume v = readVolume(write("a.vti", vtiFile("", "type=\"Float64\" format=\"ascii\"", text)));
  expectTestVolume(v, kTurned);
  EXPECT_EQ(v.sampleType, "float64");
}

TEST_F(VtkImageRead, InlineBinaryPlainAndCompressed) {
  const std::string data = pack<float>(testValues(), false);
  const std::string plain = base64(words<std::uint32_t>({data.size()}, false) + data);
  expectTestVolume(readVolume(write("a.vti", vtiFile("byte_order=\"LittleEndian\"", "type=\"Float32\" format=\"binary\"", plain))),
                   kTurned);
  // Compressed, VTK encodes the header and the blocks as two base64 runs.
  const std::string blocks = zlibBlocks<std::uint32_t>(data, 64, false);
  const std::size_t headerSize = 4 * (3 + 4);
  const std::string text = base64(blocks.substr(0, headerSize)) + base64(blocks.substr(headerSize));
  expectTestVolume(readVolume(write("b.vti", vtiFile("compressor=\"vtkZLibDataCompressor\"",
                                                      "type=\"Float32\" format=\"binary\"", "\n" + text + "\n"))),
                   kTurned);
}

TEST_F(VtkImageRead, AppendedRawBigEndianUInt64Headers) {
  const std::string data = pack<std::int16_t>(testValues(), true);
  const std::string appended = "raw\">\n _" + words<std::uint64_t>({data.size()}, true) + data + "\n  </AppendedData>\n";
  const Volume v = readVolume(write("a.vti", vtiFile("byte_order=\"BigEndian\" header_type=\"UInt64\"",
                                                      "type=\"Int16\" format=\"appended\" offset=\"0\"", "", appended)));
  expectTestVolume(v, kTurned);
  EXPECT_EQ(v.sampleType, "int16");
}

TEST_F(VtkImageRead, AppendedCompressedRawAndBase64AtAnOffset) {
  const std::string data = pack<std::uint16_t>(testValues(), false);
  const std::string blocks = zlibBlocks<std::uint32_t>(data, 50, false);
  const std::string raw = "raw\">_" + std::string(9, '\0') + blocks + "</AppendedData>\n";
  const char* file = "compressor=\"vtkZLibDataCompressor\"";
  expectTestVolume(readVolume(write("a.vti", vtiFile(file, "type=\"UInt16\" format=\"appended\" offset=\"9\"", "", raw))),
                   kTurned);
  const std::string b64 = "base64\">_AAAA" + base64(blocks) + "</AppendedData>\n";
  expectTestVolume(readVolume(write("b.vti", vtiFile(file, "type=\"UInt16\" format=\"appended\" offset=\"4\"", "", b64))),
                   kTurned);
}

// ---- legacy VTK ---------------------------------------------------------------------

TEST_F(VtkLegacyRead, AsciiWithSpacingAndOrigin) {
  std::string text;
  for (double v : testValues()) text += std::to_string(v) + (int(v) % 7 ? " " : "\n");
  const Volume v = readVolume(write("a.vtk", "# vtk DataFile Version 3.0\nthe test grid\nASCII\nDATASET STRUCTURED_POINTS\n"
                                             "DIMENSIONS 3 4 5\nSPACING 0.5 1.25 2\nORIGIN 10 -20 30\n\nPOINT_DATA 60\n"
                                             "SCALARS v float 1\nLOOKUP_TABLE default\n" + text +
                                             "\nSCALARS more float\nLOOKUP_TABLE default\n1 2 3\n"));
  expectTestVolume(v, kIdentity);
  EXPECT_EQ(v.sampleType, "float32");
}

TEST_F(VtkLegacyRead, BinaryIsBigEndian) {
  const Volume v = readVolume(write("a.vtk", "# vtk DataFile Version 2.0\nbinary grid\nBINARY\nDATASET STRUCTURED_POINTS\n"
                                             "DIMENSIONS 3 4 5\nASPECT_RATIO 0.5 1.25 2\nORIGIN 10 -20 30\nPOINT_DATA 60\n"
                                             "SCALARS v short\nLOOKUP_TABLE default\n" + pack<std::int16_t>(testValues(), true) + "\n"));
  expectTestVolume(v, kIdentity);
  EXPECT_EQ(v.sampleType, "int16");
}

// ---- INRIMAGE --------------------------------------------------------------------

std::string inrHeader(const std::string& fields, std::size_t size = 256) {
  std::string h = "#INRIMAGE-4#{\nXDIM=3\nYDIM=4\nZDIM=5\nVDIM=1\n" + fields + "VX=0.5\nVY=1.25\nVZ=2\n";
  h += std::string(size - h.size() - 4, '\n');
  return h + "##}\n";
}

TEST_F(InrimageRead, LittleAndBigEndianAndGzip) {
  const std::string little = inrHeader("TYPE=float\nPIXSIZE=32 bits\nSCALE=2**0\nCPU=decm\n") + pack<float>(testValues(), false);
  expectTestVolume(readVolume(write("a.inr", little)), kIdentity, Vec3{0, 0, 0});
  const std::string big = inrHeader("TYPE=signed fixed\nPIXSIZE=16 bits\nCPU=sun\nXO=10\nYO=-20\nZO=30\n", 512) +
                          pack<std::int16_t>(testValues(), true);
  const Volume v = readVolume(write("b.inr", big));
  expectTestVolume(v, kIdentity);
  EXPECT_EQ(v.sampleType, "int16");
  expectTestVolume(readVolume(write("c.inr.gz", gzipBytes(little))), kIdentity, Vec3{0, 0, 0});
}

}  // namespace
}  // namespace photic::test
