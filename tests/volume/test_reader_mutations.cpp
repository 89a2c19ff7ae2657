// Damaged copies of a file of each format, cut short at many points and with
// bytes overwritten: each must read or throw InputError, never crash, hang or
// read out of bounds (the sanitizer build runs the same cases).
#include <gtest/gtest.h>

#include <cstdint>
#include <random>

#include "photic/core/error.h"
#include "photic/volume/volume.h"
#include "reader_files.h"

namespace photic::test {
namespace {

using ReaderMutations = VolumeFiles;

std::string assetBytes(const std::string& name) {
  std::ifstream in(std::string(PHOTIC_SOURCE_DIR) + "/assets/volumes/" + name, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// Reads every damaged copy; returns how many were refused.
int readDamaged(const std::string& original, const std::string& path) {
  std::mt19937 random(7);
  int refused = 0;
  auto attempt = [&](const std::string& bytes) {
    std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
    try {
      readVolume(path);
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << e.what();
      ++refused;
    }
  };
  for (int cut = 1; cut < 24; ++cut) attempt(original.substr(0, original.size() * std::size_t(cut) / 24));
  for (int n = 0; n < 60; ++n) {
    std::string bytes = original;
    // Mostly in the header, where a changed byte changes the meaning.
    const std::size_t span = n % 3 == 0 ? bytes.size() : std::min<std::size_t>(bytes.size(), 600);
    for (int k = 0; k < 1 + n % 4; ++k) bytes[random() % span] = char(random() % 256);
    attempt(bytes);
  }
  return refused;
}

TEST_F(ReaderMutations, EveryFormatReadsOrRefuses) {
  const std::string local = "NDims = 3\nDimSize = 3 4 5\nElementSpacing = 0.5 1.25 2\nElementType = MET_FLOAT\n"
                            "CompressedData = True\nElementDataFile = LOCAL\n" + deflateBytes(pack<float>(testValues(), false));
  const std::string vtk = "# vtk DataFile Version 3.0\nt\nASCII\nDATASET STRUCTURED_POINTS\nDIMENSIONS 3 4 5\n"
                          "SPACING 1 2 3\nPOINT_DATA 60\nSCALARS v int\nLOOKUP_TABLE default\n";
  std::string text;
  for (double v : testValues()) text += std::to_string(int(v)) + " ";
  const std::pair<std::string, std::string> files[] = {
      {"a.mha", local},
      {"b.vtk", vtk + text},
      {"c.vti", assetBytes("hydrogen.vti")},
      {"d.vtk", assetBytes("ironProt.vtk")},
      {"e.inr", assetBytes("skull_2.9.inr")},
      {"f.nii", niftiHeader(NiftiHeader{}) + pack<std::int16_t>(testValues(), false)},
  };
  for (const auto& [name, bytes] : files) {
    ASSERT_FALSE(bytes.empty()) << name;
    const int refused = readDamaged(bytes, (dir_ / name).string());
    EXPECT_GT(refused, 23 / 2) << name;  // most cuts lose data
  }
}

}  // namespace
}  // namespace photic::test
