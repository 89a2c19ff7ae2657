// INRIMAGE-4 (.inr, .inr.gz), the format of Inria's tools and CGAL's mesh
// generation data: a text header of KEY=value lines padded with newlines to
// a multiple of 256 bytes and closed by "##}\n", then the samples, x fastest.
// A gzipped file (as CGAL ships them) is inflated whole first.
#include "readers.h"
#include "samples.h"

namespace photic::volume_io {

namespace {

struct InrHeader {
  std::optional<int> dim[3];
  int vdim = 1;
  std::string type;
  int bits = 0;
  std::string cpu;
  Vec3 spacing{1, 1, 1};
  Vec3 origin{0, 0, 0};
};

SampleType sampleTypeOf(const std::string& path, const InrHeader& h) {
  const bool fixed = h.type == "unsigned fixed" || h.type == "signed fixed";
  const bool isSigned = h.type == "signed fixed";
  if (fixed && h.bits == 8) return isSigned ? SampleType::Int8 : SampleType::UInt8;
  if (fixed && h.bits == 16) return isSigned ? SampleType::Int16 : SampleType::UInt16;
  if (fixed && h.bits == 32) return isSigned ? SampleType::Int32 : SampleType::UInt32;
  if (h.type == "float" && h.bits == 32) return SampleType::Float32;
  if (h.type == "float" && h.bits == 64) return SampleType::Float64;
  fail(path, "unsupported sample type TYPE=" + quote(h.type) + " PIXSIZE=" + std::to_string(h.bits) +
                 " bits (supported: unsigned fixed and signed fixed of 8, 16, 32 bits; float of 32, 64 bits)");
}

bool bigEndianCpu(const std::string& path, const std::string& cpu) {
  // Without CPU the writer was a PC (every writer we know names it otherwise).
  if (cpu.empty() || cpu == "decm" || cpu == "alpha" || cpu == "pc") return false;
  if (cpu == "sun" || cpu == "sgi") return true;
  fail(path, "unknown CPU=" + quote(cpu) + " (known: decm alpha pc little-endian, sun sgi big-endian)");
}

double realValue(const std::string& path, std::string_view key, std::string_view value) {
  const std::optional<double> v = parseReal(value);
  if (!v) fail(path, std::string(key) + " is not a number: " + quote(value));
  return *v;
}

InrHeader parseHeader(const std::string& path, std::string_view header) {
  InrHeader h;
  LineCursor lines{header};
  lines.line();  // the magic line, checked by the caller
  while (const std::optional<std::string_view> line = lines.line()) {
    if (line->empty() || line->front() == '#') continue;
    const auto kv = keyValue(*line);
    if (!kv) fail(path, "bad INRIMAGE header line " + quote(*line) + " (expected KEY=value)");
    const auto [key, value] = *kv;
    const int axis = key == "XDIM" ? 0 : key == "YDIM" ? 1 : key == "ZDIM" ? 2 : -1;
    if (axis >= 0 || key == "VDIM") {
      const std::optional<long long> n = parseInteger(value);
      if (!n || *n < 1 || *n > (1 << 30)) fail(path, std::string(key) + " must be a positive integer, not " + quote(value));
      if (axis >= 0) h.dim[axis] = int(*n);
      else h.vdim = int(*n);
    } else if (key == "TYPE") {
      h.type = std::string(value);
    } else if (key == "PIXSIZE") {
      const std::vector<std::string_view> w = words(value);
      const std::optional<long long> bits = w.size() == 2 && w[1] == "bits" ? parseInteger(w[0]) : std::nullopt;
      if (!bits) fail(path, "PIXSIZE must be 'N bits', not " + quote(value));
      h.bits = int(*bits);
    } else if (key == "SCALE") {
      // Fixed-point scaling; every file we know writes 2**0 (none), and a
      // scale we do not apply would shift every isovalue silently.
      if (value != "2**0") fail(path, "unsupported SCALE=" + quote(value) + " (only 2**0 is read)");
    } else if (key == "CPU") {
      h.cpu = std::string(value);
    } else if (key == "VX" || key == "VY" || key == "VZ") {
      (key == "VX" ? h.spacing.x : key == "VY" ? h.spacing.y : h.spacing.z) = realValue(path, key, value);
    } else if (key == "XO" || key == "YO" || key == "ZO") {
      (key == "XO" ? h.origin.x : key == "YO" ? h.origin.y : h.origin.z) = realValue(path, key, value);
    }
  }
  return h;
}

}  // namespace

Volume readInrimage(const std::string& path, std::string_view fileBytes) {
  std::string inflated;
  if (isGzip(fileBytes)) {
    inflated = inflateStream(path, fileBytes, 4096 + kMaxVoxels * 8, "gzip data");
    fileBytes = inflated;
  }
  constexpr std::string_view kMagic = "#INRIMAGE-4#{";
  if (fileBytes.substr(0, kMagic.size()) != kMagic)
    fail(path, "not an INRIMAGE-4 file (it does not start with '#INRIMAGE-4#{')");
  constexpr std::string_view kEnd = "##}\n";
  const std::size_t end = fileBytes.find(kEnd);
  if (end == std::string_view::npos) fail(path, "truncated INRIMAGE header (no closing '##}' line)");
  const std::size_t headerSize = end + kEnd.size();
  if (headerSize % 256 != 0)
    fail(path, "bad INRIMAGE header: " + std::to_string(headerSize) + " bytes, not a multiple of 256");
  const InrHeader h = parseHeader(path, fileBytes.substr(0, end));
  static const char* const kDimNames[] = {"XDIM", "YDIM", "ZDIM"};
  Volume v;
  for (int a = 0; a < 3; ++a) {
    if (!h.dim[a]) fail(path, std::string("the INRIMAGE header has no ") + kDimNames[a]);
    v.dims[a] = *h.dim[a];
  }
  if (h.vdim != 1)
    fail(path, "VDIM=" + std::to_string(h.vdim) + ": only scalar volumes (VDIM=1) are read");
  const SampleType type = sampleTypeOf(path, h);
  v.spacing = h.spacing;
  v.origin = h.origin;
  checkGrid(path, v);
  v.values = decodeExactly(path, fileBytes.substr(headerSize), type, bigEndianCpu(path, h.cpu), v.voxelCount());
  v.sampleType = sampleTypeName(type);
  return v;
}

}  // namespace photic::volume_io
