// NIfTI-1 files written byte by byte from the standard's header layout (348
// bytes, then 4 bytes of extension flags, data at 352), so the test needs no
// writer of nifticlib's: the sform, the qform's quaternion, pixdim alone,
// scl_slope/scl_inter, both byte orders, gzip, and the damaged cases.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "photic/core/error.h"
#include "photic/volume/volume.h"
#include "reader_files.h"

namespace photic::test {
namespace {

const std::array<Vec3, 3> kIdentity{Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}};

// The test grid's sform: the axes times the spacing as columns, the origin last.
NiftiHeader withSform() {
  NiftiHeader h;
  h.sformCode = 1;
  const double s[3] = {kSpacing.x, kSpacing.y, kSpacing.z};
  for (int c = 0; c < 3; ++c) {
    h.srow[0][c] = float(kTurned[c].x * s[c]);
    h.srow[1][c] = float(kTurned[c].y * s[c]);
    h.srow[2][c] = float(kTurned[c].z * s[c]);
  }
  h.srow[0][3] = float(kOrigin.x);
  h.srow[1][3] = float(kOrigin.y);
  h.srow[2][3] = float(kOrigin.z);
  return h;
}

using NiftiRead = VolumeFiles;

TEST_F(NiftiRead, SformWithScaling) {
  NiftiHeader h = withSform();
  h.slope = 2;
  h.inter = 1;
  h.qformCode = 1;  // the sform wins over a qform of identity
  const Volume v = readVolume(write("a.nii", niftiHeader(h) + pack<std::int16_t>(testValues(), false)));
  expectTestVolume(v, kTurned, kOrigin, 2, 1);
  EXPECT_EQ(v.sampleType, "int16");
}

TEST_F(NiftiRead, QformQuaternionBigEndianFloat) {
  NiftiHeader h;
  h.bigEndian = true;
  h.datatype = 16;  // DT_FLOAT32
  h.bitpix = 32;
  h.qformCode = 1;
  h.quatern[2] = float(std::sqrt(0.5));  // 90° about z: b = c = 0, d = sin 45°
  h.qoffset[0] = float(kOrigin.x);
  h.qoffset[1] = float(kOrigin.y);
  h.qoffset[2] = float(kOrigin.z);
  h.slope = 1;  // with inter 0: no scaling
  const Volume v = readVolume(write("a.nii", niftiHeader(h) + pack<float>(testValues(), true)));
  expectTestVolume(v, kTurned);
  EXPECT_EQ(v.sampleType, "float32");
}

TEST_F(NiftiRead, PixdimAloneAndGzip) {
  const std::string file = niftiHeader(NiftiHeader{}) + pack<std::int16_t>(testValues(), false);
  expectTestVolume(readVolume(write("a.nii", file)), kIdentity, Vec3{0, 0, 0});
  NiftiHeader h = withSform();
  h.datatype = 2;  // DT_UINT8
  h.bitpix = 8;
  std::vector<double> small = testValues();
  for (double& x : small) x = std::fmod(x, 256.0);
  const Volume v = readVolume(write("b.NII.GZ", gzipBytes(niftiHeader(h) + pack<std::uint8_t>(small, false))));
  EXPECT_EQ(v.sampleType, "uint8");
  EXPECT_EQ(v.at(2, 3, 4), float(432 % 256));
  EXPECT_NEAR(v.worldPosition(1, 0, 0).y, kOrigin.y + kSpacing.x, 1e-6);
}

TEST_F(NiftiRead, DamagedFilesAreInputErrors) {
  const std::string header = niftiHeader(withSform());
  const std::string data = pack<std::int16_t>(testValues(), false);
  const std::string truncated = write("short.nii", header + data.substr(0, 50));
  std::string m = inputErrorOf([&] { readVolume(truncated); });
  EXPECT_NE(m.find(truncated + ": truncated: expected 120 bytes of data, found 50"), std::string::npos) << m;

  const std::string gz = write("short.nii.gz", gzipBytes(header + data.substr(0, 50)));
  m = inputErrorOf([&] { readVolume(gz); });
  EXPECT_NE(m.find(gz + ": truncated or damaged image data"), std::string::npos) << m;

  const std::string garbage = write("garbage.nii", std::string(400, 'g'));
  m = inputErrorOf([&] { readVolume(garbage); });
  EXPECT_NE(m.find(garbage + ": not a readable NIfTI"), std::string::npos) << m;

  NiftiHeader complex = withSform();
  complex.datatype = 32;  // DT_COMPLEX64
  complex.bitpix = 64;
  const std::string unsupported = write("complex.nii", niftiHeader(complex) + std::string(480, '\0'));
  m = inputErrorOf([&] { readVolume(unsupported); });
  EXPECT_NE(m.find(unsupported + ": unsupported NIfTI datatype"), std::string::npos) << m;

  NiftiHeader flat;
  flat.pixdim[2] = -1.25f;  // nifticlib itself turns a zero into 1
  const std::string noSpacing = write("flat.nii", niftiHeader(flat) + data);
  m = inputErrorOf([&] { readVolume(noSpacing); });
  EXPECT_NE(m.find(noSpacing + ": bad spacing"), std::string::npos) << m;
}

}  // namespace
}  // namespace photic::test
