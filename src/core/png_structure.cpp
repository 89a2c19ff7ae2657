#include "png_structure.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <fstream>

namespace photic::detail {

namespace {

constexpr unsigned char kPngSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

std::uint64_t bigEndian32(const unsigned char* b) {
  return (std::uint64_t(b[0]) << 24) | (std::uint64_t(b[1]) << 16) | (std::uint64_t(b[2]) << 8) | b[3];
}

}  // namespace

bool hasPngSignature(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  unsigned char head[8] = {};
  return file.read(reinterpret_cast<char*>(head), 8) && std::equal(head, head + 8, kPngSignature);
}

std::string pngChunkProblem(const std::string& path) {
  std::ifstream file(path, std::ios::binary | std::ios::ate);
  if (!file) return "cannot open for reading";
  const std::uint64_t size = std::uint64_t(file.tellg());
  for (std::uint64_t chunk = 8;;) {
    if (chunk + 12 > size) return "truncated PNG file (it ends before its IEND chunk)";
    unsigned char header[8];
    file.seekg(std::streamoff(chunk));
    if (!file.read(reinterpret_cast<char*>(header), 8)) return "cannot read the PNG file";
    const std::uint64_t next = chunk + 12 + bigEndian32(header);
    if (next > size) return "truncated PNG file (a chunk runs past the end of the file)";
    if (std::memcmp(header + 4, "IEND", 4) == 0) return {};
    chunk = next;
  }
}

}  // namespace photic::detail
