// MetaImage (ITK's MetaIO): a text header of "Key = Value" lines ending with
// ElementDataFile, then the data: in the same file after that line (.mha,
// ElementDataFile = LOCAL) or in the file it names, relative to the header
// (.mhd). Keys are matched without regard to case, as MetaIO writers differ.
//
// Orientation: the nine numbers of TransformMatrix (or Rotation, Orientation)
// are three triples, the i-th the direction of grid axis i: ITK's
// MetaImageIO sets direction i from numbers 3i..3i+2, so read as a row-major
// matrix the axes are its rows, and ITK's direction matrix (axes as columns)
// is its transpose.
#include <algorithm>
#include <filesystem>

#include "readers.h"
#include "samples.h"

namespace photic::volume_io {

namespace {

struct MetaHeader {
  std::optional<std::array<int, 3>> dims;
  Vec3 spacing{1, 1, 1};
  bool haveSpacing = false;
  Vec3 origin{0, 0, 0};
  std::array<Vec3, 3> axes{Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}};
  std::optional<SampleType> type;
  bool bigEndian = false;
  bool binary = true;
  bool compressed = false;
  long long headerSize = 0;
  std::string dataFile;
  std::size_t dataStart = 0;  // for LOCAL: just past the ElementDataFile line
};

constexpr SampleTypeNames kMetaTypes = {"MET_UCHAR", "MET_CHAR",  "MET_USHORT", "MET_SHORT",
                                        "MET_UINT",  "MET_INT",   "MET_FLOAT",  "MET_DOUBLE"};

bool boolean(const std::string& path, std::string_view key, std::string_view value) {
  const std::string v = lower(value);
  if (v == "true" || v == "1") return true;
  if (v == "false" || v == "0") return false;
  fail(path, std::string(key) + " must be True or False, not " + quote(value));
}

MetaHeader parseHeader(const std::string& path, std::string_view bytes) {
  MetaHeader h;
  LineCursor lines{bytes};
  bool first = true;
  while (const std::optional<std::string_view> line = lines.line()) {
    if (trim(*line).empty()) continue;
    const auto kv = keyValue(*line);
    if (!kv) fail(path, first ? "not a MetaImage file (the first line is not 'Key = Value')"
                              : "bad MetaImage header line " + quote(*line) + " (expected 'Key = Value')");
    first = false;
    const std::string key = lower(kv->first);
    const std::string_view value = kv->second;
    if (key == "objecttype") {
      if (lower(value) != "image") fail(path, "ObjectType " + quote(value) + " is not an Image");
    } else if (key == "ndims") {
      if (value != "3") fail(path, "NDims = " + std::string(value) + ": only 3D volumes (NDims = 3) are read");
    } else if (key == "dimsize") {
      h.dims = dimsField(path, "DimSize", value);
    } else if (key == "elementspacing" || (key == "elementsize" && !h.haveSpacing)) {
      // ElementSize is the voxel's extent; spacing when no ElementSpacing says otherwise.
      h.spacing = vectorField(path, kv->first, value);
      h.haveSpacing = key == "elementspacing";
    } else if (key == "offset" || key == "position" || key == "origin") {
      h.origin = vectorField(path, kv->first, value);
    } else if (key == "transformmatrix" || key == "rotation" || key == "orientation") {
      const std::optional<std::vector<double>> m = parseReals(value, 9);
      if (!m) fail(path, std::string(kv->first) + " must be 9 finite numbers, not " + quote(value));
      for (int a = 0; a < 3; ++a) h.axes[a] = {(*m)[3 * a], (*m)[3 * a + 1], (*m)[3 * a + 2]};
    } else if (key == "elementtype") {
      h.type = sampleTypeIn(kMetaTypes, value);
      if (!h.type) fail(path, "unsupported ElementType " + quote(value) + " (supported: " + listed(kMetaTypes) + ")");
    } else if (key == "binarydatabyteordermsb" || key == "elementbyteordermsb") {
      h.bigEndian = boolean(path, kv->first, value);
    } else if (key == "binarydata") {
      h.binary = boolean(path, kv->first, value);
    } else if (key == "compresseddata") {
      h.compressed = boolean(path, kv->first, value);
    } else if (key == "headersize") {
      const std::optional<long long> n = parseInteger(value);
      if (!n || *n < -1) fail(path, "HeaderSize must be -1 or a byte count, not " + quote(value));
      h.headerSize = *n;
    } else if (key == "elementnumberofchannels") {
      if (value != "1")
        fail(path, "ElementNumberOfChannels = " + std::string(value) + ": only scalar volumes (1 channel) are read");
    } else if (key == "elementdatafile") {
      h.dataFile = std::string(value);
      h.dataStart = std::min(lines.next, bytes.size());
      return h;
    }
  }
  fail(path, "the MetaImage header has no ElementDataFile line");
}

// The bytes of the samples within `data` (the whole data file, or what
// follows a LOCAL header), HeaderSize skipped.
std::string_view payload(const std::string& path, std::string_view data, const MetaHeader& h, std::size_t expected) {
  if (h.headerSize == -1) {
    if (h.compressed) fail(path, "HeaderSize = -1 (data at the end) cannot be used with CompressedData");
    if (data.size() < expected)
      fail(path, "truncated: expected " + std::to_string(expected) + " bytes of data, found " + std::to_string(data.size()));
    return data.substr(data.size() - expected);
  }
  if (std::size_t(h.headerSize) > data.size())
    fail(path, "truncated: HeaderSize " + std::to_string(h.headerSize) + " is beyond the end of the data (" +
                   std::to_string(data.size()) + " bytes)");
  return data.substr(std::size_t(h.headerSize));
}

}  // namespace

Volume readMetaImage(const std::string& path, std::string_view bytes) {
  const MetaHeader h = parseHeader(path, bytes);
  if (!h.dims) fail(path, "the MetaImage header has no DimSize");
  if (!h.type) fail(path, "the MetaImage header has no ElementType");
  Volume v;
  v.dims = *h.dims;
  v.spacing = h.spacing;
  v.origin = h.origin;
  v.axes = h.axes;
  checkGrid(path, v);

  const std::string local = lower(h.dataFile);
  if (local == "list" || h.dataFile.find('%') != std::string::npos)
    fail(path, "ElementDataFile = " + h.dataFile + ": data split over several files is not read");
  std::string dataPath = path, external;
  std::string_view data;
  if (local == "local") {
    data = bytes.substr(h.dataStart);
  } else {
    if (h.dataFile.empty()) fail(path, "ElementDataFile is empty");
    dataPath = (std::filesystem::path(path).parent_path() / h.dataFile).string();
    std::error_code ec;
    if (!std::filesystem::is_regular_file(dataPath, ec))
      fail(path, "its data file " + dataPath + " (ElementDataFile) is not found");
    external = readFileBytes(dataPath);
    data = external;
  }

  const std::size_t count = v.voxelCount();
  const std::size_t expected = count * std::size_t(sampleSize(*h.type));
  std::string_view samples = payload(dataPath, data, h, expected);
  std::string inflated;
  if (h.compressed) {
    inflated = inflateStream(dataPath, samples, expected, "compressed data");
    samples = inflated;
  }
  v.values = h.binary ? decodeExactly(dataPath, samples, *h.type, h.bigEndian, count)
                      : parseAsciiSamples(dataPath, samples, count, false);
  v.sampleType = sampleTypeName(*h.type);
  return v;
}

}  // namespace photic::volume_io
