// What readVolume refuses, and how it says so ("PATH: problem", one line);
// the bundled samples (assets/volumes/README.md) with their documented
// grids; valueRange and valueHistogram.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>

#include "photic/core/error.h"
#include "photic/volume/volume.h"
#include "reader_files.h"

namespace photic::test {
namespace {

using ReadErrors = VolumeFiles;

#define EXPECT_INPUT_ERROR(path, call, problem)                                  \
  do {                                                                           \
    const std::string message = inputErrorOf([&] { call; });                      \
    EXPECT_EQ(message.rfind(std::string(path) + ": ", 0), 0u) << message;        \
    EXPECT_NE(message.find(problem), std::string::npos) << message;              \
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;                 \
  } while (0)

TEST_F(ReadErrors, CommonFileChecks) {
  const std::string missing = (dir_ / "none.nii").string();
  EXPECT_INPUT_ERROR(missing, readVolume(missing), "file not found");
  EXPECT_INPUT_ERROR(dir_.string(), readVolume(dir_.string()), "is a directory");
  const std::string empty = write("empty.mha", "");
  EXPECT_INPUT_ERROR(empty, readVolume(empty), "file is empty");
  const std::string unknown = write("scan.dcm", "x");
  EXPECT_INPUT_ERROR(unknown, readVolume(unknown), "unknown volume format '.dcm' (supported: .nii.gz");
  const std::string raw = write("a.raw", "1234");
  EXPECT_INPUT_ERROR(raw, readVolume(raw), "a .raw file has no header");
}

TEST_F(ReadErrors, RawSizeAndHeader) {
  const std::string path = write("a.raw", pack<std::int16_t>(testValues(), false));
  RawVolumeHeader h{{kNx, kNy, kNz}, "int16", kSpacing, false, 0};
  h.dims[2] = 6;
  EXPECT_INPUT_ERROR(path, readVolume(path, h), "truncated: expected 144 bytes of data, found 120");
  h.dims[2] = 4;
  EXPECT_INPUT_ERROR(path, readVolume(path, h), "size mismatch: 120 bytes of data where the header's dims and type make 96");
  h.dims[2] = 5;
  h.sampleType = "int64";
  EXPECT_INPUT_ERROR(path, readVolume(path, h), "unsupported sample type 'int64'");
  h.sampleType = "int16";
  h.dims = {0, 4, 5};
  EXPECT_INPUT_ERROR(path, readVolume(path, h), "bad dimensions 0 x 4 x 5");
  h.dims = {2048, 1024, 1024};
  EXPECT_INPUT_ERROR(path, readVolume(path, h), "exceed the limit of 1024^3");
  h.dims = {kNx, kNy, kNz};
  h.spacing.y = std::numeric_limits<double>::quiet_NaN();
  EXPECT_INPUT_ERROR(path, readVolume(path, h), "bad spacing");
  h.spacing.y = -1;
  EXPECT_INPUT_ERROR(path, readVolume(path, h), "bad spacing");
}

TEST_F(ReadErrors, MetaImage) {
  const std::string head = "NDims = 3\nDimSize = 3 4 5\nElementType = MET_SHORT\n";
  const std::string data = pack<std::int16_t>(testValues(), false);
  const std::string truncated = write("a.mha", head + "ElementDataFile = LOCAL\n" + data.substr(0, 100));
  EXPECT_INPUT_ERROR(truncated, readVolume(truncated), "truncated: expected 120 bytes of data, found 100");
  const std::string channels = write("b.mha", head + "ElementNumberOfChannels = 3\nElementDataFile = LOCAL\n");
  EXPECT_INPUT_ERROR(channels, readVolume(channels), "ElementNumberOfChannels = 3: only scalar volumes");
  const std::string type = write("c.mha", "NDims = 3\nDimSize = 3 4 5\nElementType = MET_LONG_LONG\nElementDataFile = LOCAL\n");
  EXPECT_INPUT_ERROR(type, readVolume(type), "unsupported ElementType 'MET_LONG_LONG'");
  const std::string noData = write("d.mhd", head + "ElementDataFile = d.raw\n");
  EXPECT_INPUT_ERROR(noData, readVolume(noData), "d.raw (ElementDataFile) is not found");
  const std::string garbage = write("e.mhd", std::string("\x89PNG\r\n\x1a\n\0\0garbage", 17));
  EXPECT_INPUT_ERROR(garbage, readVolume(garbage), "not a MetaImage file");
  const std::string z = deflateBytes(data);
  const std::string cut = write("f.mha", head + "CompressedData = True\nElementDataFile = LOCAL\n" + z.substr(0, z.size() / 2));
  EXPECT_INPUT_ERROR(cut, readVolume(cut), "truncated compressed data");
  const std::string spacing = write("g.mha", head + "ElementSpacing = 1 0 1\nElementDataFile = LOCAL\n" + data);
  EXPECT_INPUT_ERROR(spacing, readVolume(spacing), "bad spacing");
  const std::string dims = write("h.mha", "NDims = 3\nDimSize = 3 4\nElementType = MET_SHORT\nElementDataFile = LOCAL\n");
  EXPECT_INPUT_ERROR(dims, readVolume(dims), "DimSize must be 3 positive integers");
}

TEST_F(ReadErrors, VtkImage) {
  const std::string grid = "<VTKFile type=\"ImageData\" compressor=\"vtkZLibDataCompressor\"><ImageData WholeExtent=\"0 2 0 3 0 4\">";
  const std::string data = pack<float>(testValues(), false);
  std::string blocks = deflateBytes(data);
  blocks = pack<std::uint32_t>({1, double(data.size()), 0, double(blocks.size())}, false) + blocks.substr(0, 20);
  const std::string cut = write("a.vti", grid + "<Piece><PointData><DataArray type=\"Float32\" format=\"appended\" offset=\"0\"/>"
                                                "</PointData></Piece></ImageData><AppendedData encoding=\"raw\">_" + blocks);
  EXPECT_INPUT_ERROR(cut, readVolume(cut), "truncated compressed data");
  const std::string pieces = write("b.vti", grid + "<Piece></Piece><Piece></Piece></ImageData></VTKFile>");
  EXPECT_INPUT_ERROR(pieces, readVolume(pieces), "several <Piece> elements");
  const std::string poly = write("c.vti", "<VTKFile type=\"PolyData\"><PolyData></PolyData></VTKFile>");
  EXPECT_INPUT_ERROR(poly, readVolume(poly), "VTKFile type 'PolyData' is not a volume");
  const std::string type = write("d.vti", grid + "<Piece><PointData><DataArray type=\"Int64\" format=\"ascii\">1</DataArray>"
                                                 "</PointData></Piece></ImageData></VTKFile>");
  EXPECT_INPUT_ERROR(type, readVolume(type), "unsupported DataArray type 'Int64'");
  const std::string text = write("e.vti", grid + "<Piece><PointData><DataArray type=\"Int8\" format=\"binary\">AAAA*AAA"
                                                 "</DataArray></PointData></Piece></ImageData></VTKFile>");
  EXPECT_INPUT_ERROR(text, readVolume(text), "bad base64 data: '*'");
  const std::string garbage = write("f.vti", "garbage");
  EXPECT_INPUT_ERROR(garbage, readVolume(garbage), "not a VTK XML file");
}

TEST_F(ReadErrors, VtkLegacyAndInrimage) {
  const std::string poly = write("a.vtk", "# vtk DataFile Version 3.0\nmesh\nASCII\nDATASET POLYDATA\nPOINTS 0 float\n");
  EXPECT_INPUT_ERROR(poly, readVolume(poly), "DATASET POLYDATA is not a volume");
  const std::string head = "# vtk DataFile Version 3.0\ngrid\nBINARY\nDATASET STRUCTURED_POINTS\nDIMENSIONS 3 4 5\n"
                           "POINT_DATA 60\nSCALARS v ";
  const std::string cut = write("b.vtk", head + "float\nLOOKUP_TABLE default\n" + std::string(200, '\0'));
  EXPECT_INPUT_ERROR(cut, readVolume(cut), "truncated: expected 240 bytes of data, found 200");
  const std::string type = write("c.vtk", head + "bit\nLOOKUP_TABLE default\n");
  EXPECT_INPUT_ERROR(type, readVolume(type), "unsupported SCALARS type 'bit'");
  const std::string garbage = write("d.vtk", "solid cube\nfacet normal 0 0 1\n");
  EXPECT_INPUT_ERROR(garbage, readVolume(garbage), "not a legacy VTK file");

  const std::string vector = "#INRIMAGE-4#{\nXDIM=3\nYDIM=4\nZDIM=5\nVDIM=3\nTYPE=float\nPIXSIZE=32 bits\n";
  const std::string vdim = write("a.inr", vector + std::string(256 - vector.size() - 4, '\n') + "##}\n");
  EXPECT_INPUT_ERROR(vdim, readVolume(vdim), "VDIM=3: only scalar volumes");
  const std::string odd = write("b.inr", vector + "##}\n");
  EXPECT_INPUT_ERROR(odd, readVolume(odd), "not a multiple of 256");
  const std::string scalar = "#INRIMAGE-4#{\nXDIM=3\nYDIM=4\nZDIM=5\nTYPE=unsigned fixed\nPIXSIZE=8 bits\n";
  const std::string header = scalar + std::string(256 - scalar.size() - 4, '\n') + "##}\n";
  const std::string shortData = write("c.inr", header + std::string(59, '\1'));
  EXPECT_INPUT_ERROR(shortData, readVolume(shortData), "truncated: expected 60 bytes of data, found 59");
  const std::string notInr = write("d.inr", std::string(300, 'x'));
  EXPECT_INPUT_ERROR(notInr, readVolume(notInr), "not an INRIMAGE-4 file");
  const std::string gz = write("e.inr.gz", gzipBytes(header + std::string(60, '\1')).substr(0, 30));
  EXPECT_INPUT_ERROR(gz, readVolume(gz), "truncated gzip data");
}

// ---- the bundled samples ----------------------------------------------------------

std::string asset(const std::string& name) { return std::string(PHOTIC_SOURCE_DIR) + "/assets/volumes/" + name; }

void expectSample(const Volume& v, std::array<int, 3> dims, const char* type, Vec3 spacing, float lo, float hi) {
  EXPECT_EQ(v.dims, dims);
  EXPECT_EQ(v.values.size(), std::size_t(dims[0]) * dims[1] * dims[2]);
  EXPECT_EQ(v.sampleType, type);
  EXPECT_NEAR(v.spacing.x, spacing.x, 1e-5);
  EXPECT_NEAR(v.spacing.y, spacing.y, 1e-5);
  EXPECT_NEAR(v.spacing.z, spacing.z, 1e-5);
  const ValueRange r = valueRange(v);
  EXPECT_GE(r.min, lo);
  EXPECT_LE(r.max, hi);
  EXPECT_GT(r.max, r.min);
}

TEST(BundledVolumes, ReadWithTheirDocumentedGrids) {
  const Volume head = readVolume(asset("HeadMRVolume.mhd"));
  expectSample(head, {48, 62, 42}, "uint8", {4, 4, 4}, 0, 255);
  const Volume skull = readVolume(asset("skull_2.9.inr"));
  expectSample(skull, {64, 64, 64}, "float32", {3.94305, 3.94305, 3.65079}, -1e6f, 1e6f);
  EXPECT_LT(valueRange(skull).min, 2.9f);  // CGAL's isovalue lies inside the range
  EXPECT_GT(valueRange(skull).max, 2.9f);
  const Volume hydrogen = readVolume(asset("hydrogen.vti"));
  expectSample(hydrogen, {64, 64, 64}, "float32", {1, 1, 1}, 0, 1);
  EXPECT_GT(valueRange(hydrogen).max, 0.5f);
  const Volume iron = readVolume(asset("ironProt.vtk"));
  expectSample(iron, {68, 68, 68}, "uint8", {1, 1, 1}, 0, 255);
  const Volume brain = readVolume(asset("ch2bet.nii.gz"));
  expectSample(brain, {181, 217, 181}, "uint8", {1, 1, 1}, 0, 255);
  EXPECT_EQ(brain.at(0, 0, 0), 0.0f);  // brain-extracted: the corner is background
}

// ---- statistics -------------------------------------------------------------------

TEST(VolumeStatistics, RangeAndHistogramSkipNonFinite) {
  Volume v;
  v.dims = {3, 2, 1};
  v.values = {0, 1, 2, 10, std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity()};
  const ValueRange r = valueRange(v);
  EXPECT_EQ(r.min, 0.0f);
  EXPECT_EQ(r.max, 10.0f);
  EXPECT_EQ(valueHistogram(v, 5), (std::vector<std::size_t>{2, 1, 0, 0, 1}));  // bins of width 2
  EXPECT_EQ(valueHistogram(v, 1), (std::vector<std::size_t>{4}));
  EXPECT_THROW(valueHistogram(v, 0), ParameterError);

  v.values = {7, 7, 7, std::numeric_limits<float>::quiet_NaN(), 7, 7};
  EXPECT_EQ(valueRange(v).min, 7.0f);
  EXPECT_EQ(valueHistogram(v, 3), (std::vector<std::size_t>{5, 0, 0}));
  v.values.assign(6, std::numeric_limits<float>::quiet_NaN());
  EXPECT_EQ(valueRange(v).max, 0.0f);
  EXPECT_EQ(valueHistogram(v, 2), (std::vector<std::size_t>{0, 0}));
}

TEST(VolumeFormats, ByExtensionIgnoringCase) {
  const std::pair<const char*, std::optional<VolumeFormat>> cases[] = {
      {"a/b.nii", VolumeFormat::Nifti},    {"B.NII.GZ", VolumeFormat::Nifti},     {"x.mhd", VolumeFormat::MetaImage},
      {"x.MHA", VolumeFormat::MetaImage},  {"x.vti", VolumeFormat::VtkImage},     {"x.vtk", VolumeFormat::VtkLegacy},
      {"x.inr", VolumeFormat::Inrimage},   {"x.inr.gz", VolumeFormat::Inrimage}, {"x.raw", VolumeFormat::Raw},
      {"x.gz", std::nullopt},              {"x.obj", std::nullopt},               {".nii", std::nullopt},
  };
  for (const auto& [path, format] : cases) EXPECT_EQ(volumeFormatOf(path), format) << path;
}

}  // namespace
}  // namespace photic::test
