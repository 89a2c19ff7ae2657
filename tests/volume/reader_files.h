// What the reader tests write their tiny volumes with: one known 3×4×5 grid
// (v = i + 10 j + 100 k, anisotropic spacing, an origin off zero, the axes
// turned 90° about z), packed samples, zlib/gzip and base64 of our own.
#pragma once
#include <gtest/gtest.h>
#include <zlib.h>

#include <bit>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "photic/core/error.h"
#include "photic/volume/volume.h"
#include "support/temp_dir.h"

namespace photic::test {

namespace fs = std::filesystem;

inline constexpr int kNx = 3, kNy = 4, kNz = 5;
inline const Vec3 kSpacing{0.5, 1.25, 2.0};
inline const Vec3 kOrigin{10, -20, 30};
// Turned 90° about z: i runs along +y, j along -x.
inline const std::array<Vec3, 3> kTurned{Vec3{0, 1, 0}, Vec3{-1, 0, 0}, Vec3{0, 0, 1}};

inline double testValue(int i, int j, int k) { return i + 10 * j + 100 * k; }
inline std::vector<double> testValues() {
  std::vector<double> v;
  for (int k = 0; k < kNz; ++k)
    for (int j = 0; j < kNy; ++j)
      for (int i = 0; i < kNx; ++i) v.push_back(testValue(i, j, k));
  return v;
}

// Samples as T, in the byte order asked for.
template <class T>
std::string pack(const std::vector<double>& values, bool bigEndian) {
  std::string out;
  for (double d : values) {
    const T v = T(d);
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    if (bigEndian != (std::endian::native == std::endian::big))
      for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
    out.append(b, sizeof(T));
  }
  return out;
}

// windowBits 15: zlib; 31: gzip.
inline std::string deflateBytes(const std::string& in, int windowBits = 15) {
  z_stream z{};
  EXPECT_EQ(deflateInit2(&z, 6, Z_DEFLATED, windowBits, 8, Z_DEFAULT_STRATEGY), Z_OK);
  std::string out(deflateBound(&z, uLong(in.size())) + 32, '\0');
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(in.data()));
  z.avail_in = uInt(in.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = uInt(out.size());
  EXPECT_EQ(deflate(&z, Z_FINISH), Z_STREAM_END);
  out.resize(z.total_out);
  deflateEnd(&z);
  return out;
}
inline std::string gzipBytes(const std::string& in) { return deflateBytes(in, 31); }

inline std::string base64(const std::string& in) {
  static const char* kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < in.size(); i += 3) {
    unsigned bits = unsigned(static_cast<unsigned char>(in[i])) << 16;
    if (i + 1 < in.size()) bits |= unsigned(static_cast<unsigned char>(in[i + 1])) << 8;
    if (i + 2 < in.size()) bits |= unsigned(static_cast<unsigned char>(in[i + 2]));
    out += kAlphabet[bits >> 18 & 63];
    out += kAlphabet[bits >> 12 & 63];
    out += i + 1 < in.size() ? kAlphabet[bits >> 6 & 63] : '=';
    out += i + 2 < in.size() ? kAlphabet[bits & 63] : '=';
  }
  return out;
}

// A NIfTI-1 header written byte by byte from the standard's layout (348
// bytes, then 4 bytes of extension flags, data at 352); int16 by default.
struct NiftiHeader {
  bool bigEndian = false;
  std::int16_t datatype = 4, bitpix = 16;  // DT_INT16
  float slope = 0, inter = 0;
  std::int16_t qformCode = 0, sformCode = 0;
  float quatern[3] = {0, 0, 0};
  float qoffset[3] = {0, 0, 0};
  float srow[3][4] = {};
  float pixdim[3] = {float(kSpacing.x), float(kSpacing.y), float(kSpacing.z)};
};

template <class T>
inline void put(std::string& bytes, std::size_t at, T value, bool bigEndian) {
  bytes.replace(at, sizeof(T), pack<T>({double(value)}, bigEndian));
}

inline std::string niftiHeader(const NiftiHeader& h) {
  std::string b(352, '\0');
  const bool be = h.bigEndian;
  put<std::int32_t>(b, 0, 348, be);
  const std::int16_t dim[8] = {3, kNx, kNy, kNz, 1, 1, 1, 1};
  for (int d = 0; d < 8; ++d) put<std::int16_t>(b, 40 + 2 * d, dim[d], be);
  put<std::int16_t>(b, 70, h.datatype, be);
  put<std::int16_t>(b, 72, h.bitpix, be);
  put<float>(b, 76, 1.0f, be);  // qfac
  for (int d = 0; d < 3; ++d) put<float>(b, 80 + 4 * d, h.pixdim[d], be);
  put<float>(b, 108, 352.0f, be);
  put<float>(b, 112, h.slope, be);
  put<float>(b, 116, h.inter, be);
  put<std::int16_t>(b, 252, h.qformCode, be);
  put<std::int16_t>(b, 254, h.sformCode, be);
  for (int d = 0; d < 3; ++d) put<float>(b, 256 + 4 * d, h.quatern[d], be);
  for (int d = 0; d < 3; ++d) put<float>(b, 268 + 4 * d, h.qoffset[d], be);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) put<float>(b, 280 + 16 * r + 4 * c, h.srow[r][c], be);
  b.replace(344, 4, std::string("n+1\0", 4));
  return b;
}

// A folder of its own per test (support/temp_dir.h), removed after it.
class VolumeFiles : public ::testing::Test {
 protected:
  std::string write(const std::string& name, const std::string& bytes) const {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
  }

  photic::testing::TempDir temp_{"photic-volume"};
  const fs::path& dir_ = temp_.path;
};

// Dims, every sample, spacing, origin, axes and a far corner's world position.
inline void expectTestVolume(const Volume& v, const std::array<Vec3, 3>& axes, const Vec3& origin = kOrigin,
                             double scale = 1, double offset = 0) {
  ASSERT_EQ(v.dims, (std::array<int, 3>{kNx, kNy, kNz}));
  ASSERT_EQ(v.values.size(), std::size_t(kNx * kNy * kNz));
  for (int k = 0; k < kNz; ++k)
    for (int j = 0; j < kNy; ++j)
      for (int i = 0; i < kNx; ++i) ASSERT_EQ(v.at(i, j, k), float(testValue(i, j, k) * scale + offset)) << i << j << k;
  EXPECT_NEAR(v.spacing.x, kSpacing.x, 1e-6);
  EXPECT_NEAR(v.spacing.y, kSpacing.y, 1e-6);
  EXPECT_NEAR(v.spacing.z, kSpacing.z, 1e-6);
  EXPECT_NEAR(v.origin.x, origin.x, 1e-6);
  EXPECT_NEAR(v.origin.y, origin.y, 1e-6);
  EXPECT_NEAR(v.origin.z, origin.z, 1e-6);
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(v.axes[a].x, axes[a].x, 1e-6) << "axis " << a;
    EXPECT_NEAR(v.axes[a].y, axes[a].y, 1e-6) << "axis " << a;
    EXPECT_NEAR(v.axes[a].z, axes[a].z, 1e-6) << "axis " << a;
  }
  const Vec3 corner = v.worldPosition(kNx - 1, kNy - 1, kNz - 1);
  const Vec3 want = origin + axes[0] * ((kNx - 1) * kSpacing.x) + axes[1] * ((kNy - 1) * kSpacing.y) +
                    axes[2] * ((kNz - 1) * kSpacing.z);
  EXPECT_NEAR(corner.x, want.x, 1e-6);
  EXPECT_NEAR(corner.y, want.y, 1e-6);
  EXPECT_NEAR(corner.z, want.z, 1e-6);
}

// The InputError's message, or a failure if none is thrown.
template <class F>
std::string inputErrorOf(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return {};
}

}  // namespace photic::test
