// VTK XML ImageData (.vti), one piece: the point-data array named by
// PointData's Scalars (else the first), stored as ascii, inline binary
// (base64) or appended (raw or base64), each binary form optionally
// zlib-compressed in blocks (compressor="vtkZLibDataCompressor").
//
// The file's few tags are found by a small scanner of our own rather than an
// XML library: only attributes of five elements are read, and appended raw
// data is not XML at all, so the scan stops where <AppendedData> begins.
//
// A binary array starts with a header of header_type integers (UInt32 or
// UInt64, in byte_order): uncompressed, the byte count of the data;
// compressed, the block count, the block size, the last block's size (0: a
// full block) and each block's compressed size, then the blocks.
#include <algorithm>
#include <cctype>
#include <cmath>

#include "readers.h"
#include "samples.h"

namespace photic::volume_io {

namespace {

struct Tag {
  std::string_view attributes;  // between the name and '>'
  std::size_t end = 0;          // just past '>'
  bool selfClosing = false;
};

// The first <name ...> at or after `from`, within `xml`.
std::optional<Tag> findTag(std::string_view xml, std::string_view name, std::size_t from = 0) {
  std::string open(1, '<');
  open += name;
  for (std::size_t at = xml.find(open, from); at != std::string_view::npos; at = xml.find(open, at + 1)) {
    const std::size_t after = at + open.size();
    if (after >= xml.size()) return std::nullopt;
    const char c = xml[after];
    if (c != '>' && c != '/' && !std::isspace(static_cast<unsigned char>(c))) continue;  // e.g. <PieceX
    char quote = 0;
    for (std::size_t i = after; i < xml.size(); ++i) {
      if (quote) {
        if (xml[i] == quote) quote = 0;
      } else if (xml[i] == '"' || xml[i] == '\'') {
        quote = xml[i];
      } else if (xml[i] == '>') {
        const bool self = i > after && xml[i - 1] == '/';
        return Tag{xml.substr(after, i - after - (self ? 1 : 0)), i + 1, self};
      }
    }
    return std::nullopt;
  }
  return std::nullopt;
}

std::optional<std::string_view> attribute(std::string_view attrs, std::string_view name) {
  std::size_t pos = 0;
  while (pos < attrs.size()) {
    while (pos < attrs.size() && std::isspace(static_cast<unsigned char>(attrs[pos]))) ++pos;
    const std::size_t eq = attrs.find('=', pos);
    if (eq == std::string_view::npos) return std::nullopt;
    const std::string_view key = trim(attrs.substr(pos, eq - pos));
    std::size_t q = eq + 1;
    while (q < attrs.size() && std::isspace(static_cast<unsigned char>(attrs[q]))) ++q;
    if (q >= attrs.size() || (attrs[q] != '"' && attrs[q] != '\'')) return std::nullopt;
    const std::size_t close = attrs.find(attrs[q], q + 1);
    if (close == std::string_view::npos) return std::nullopt;
    if (key == name) return attrs.substr(q + 1, close - q - 1);
    pos = close + 1;
  }
  return std::nullopt;
}

constexpr SampleTypeNames kXmlTypes = {"UInt8", "Int8", "UInt16", "Int16", "UInt32", "Int32", "Float32", "Float64"};

struct Encoding {
  bool bigEndian = false;
  int headerBytes = 4;
  bool compressed = false;
};

// The data bytes of a binary array whose header starts `blob`.
std::string arrayBytes(const std::string& path, std::string_view blob, const Encoding& e, std::size_t expected) {
  const std::size_t hw = std::size_t(e.headerBytes);
  auto word = [&](std::size_t index) {
    const std::size_t at = index * hw;
    if (blob.size() < at + hw) fail(path, "truncated binary data array: it ends inside its header");
    return unsignedAt(blob, at, e.headerBytes, e.bigEndian);
  };
  if (!e.compressed) {
    const std::uint64_t n = word(0);
    if (n != expected)
      fail(path, "size mismatch: the data array holds " + std::to_string(n) + " bytes where WholeExtent and type make " +
                     std::to_string(expected));
    if (blob.size() - hw < n)
      fail(path, "truncated: expected " + std::to_string(n) + " bytes of data, found " + std::to_string(blob.size() - hw));
    return std::string(blob.substr(hw, n));
  }
  const std::uint64_t blocks = word(0), blockSize = word(1), lastSize = word(2);
  if (blocks > blob.size() / hw) fail(path, "truncated compressed data array: its header counts " + std::to_string(blocks) + " blocks");
  const std::uint64_t last = lastSize == 0 ? blockSize : lastSize;
  // Sizes beyond the expected bytes are refused before they are multiplied.
  const bool sane = blocks == 0 || (blockSize > 0 && blockSize <= expected && last <= blockSize);
  const std::uint64_t total = !sane || blocks == 0 ? 0 : (blocks - 1) * blockSize + last;
  if (!sane || total != expected)
    fail(path, "size mismatch: the compressed data array holds " + std::to_string(total) +
                   " bytes where WholeExtent and type make " + std::to_string(expected));
  std::size_t at = (3 + std::size_t(blocks)) * hw;
  if (blob.size() < at) fail(path, "truncated compressed data array: it ends inside its header");
  std::string out;
  // Deflate packs at most about 1032:1, so a header cannot make us reserve
  // more than the blocks could inflate to.
  out.reserve(std::size_t(std::min<std::uint64_t>(expected, std::uint64_t(blob.size()) * 1032)));
  for (std::uint64_t b = 0; b < blocks; ++b) {
    const std::uint64_t size = word(3 + b);
    if (size > blob.size() - at)
      fail(path, "truncated compressed data: block " + std::to_string(b) + " of " + std::to_string(blocks) +
                     " ends past the end of the file");
    const std::size_t want = std::size_t(b + 1 == blocks ? last : blockSize);
    const std::string block = inflateStream(path, blob.substr(at, std::size_t(size)), want, "compressed data");
    if (block.size() != want)
      fail(path, "truncated compressed data: block " + std::to_string(b) + " inflates to " +
                     std::to_string(block.size()) + " bytes, not " + std::to_string(want));
    out += block;
    at += std::size_t(size);
  }
  return out;
}

Encoding fileEncoding(const std::string& path, std::string_view xml) {
  const std::optional<Tag> file = findTag(xml, "VTKFile");
  if (!file) fail(path, "not a VTK XML file (no <VTKFile> element)");
  const std::string_view type = attribute(file->attributes, "type").value_or("");
  if (type != "ImageData")
    fail(path, "VTKFile type " + quote(type) + " is not a volume: only ImageData (.vti) is read");
  Encoding e;
  const std::string_view order = attribute(file->attributes, "byte_order").value_or("LittleEndian");
  if (order != "LittleEndian" && order != "BigEndian") fail(path, "unknown byte_order " + quote(order));
  e.bigEndian = order == "BigEndian";
  const std::string_view header = attribute(file->attributes, "header_type").value_or("UInt32");
  if (header != "UInt32" && header != "UInt64") fail(path, "unknown header_type " + quote(header));
  e.headerBytes = header == "UInt64" ? 8 : 4;
  const std::optional<std::string_view> compressor = attribute(file->attributes, "compressor");
  if (compressor && !compressor->empty() && *compressor != "vtkZLibDataCompressor")
    fail(path, "unsupported compressor " + quote(*compressor) + " (only vtkZLibDataCompressor is read)");
  e.compressed = compressor && !compressor->empty();
  return e;
}

// Origin, spacing, direction and extent into the volume; origin moved to
// the extent's first point, which VTK places at Origin + D (x0 sx, ...).
void readGrid(const std::string& path, std::string_view xml, Volume& v) {
  const std::optional<Tag> image = findTag(xml, "ImageData");
  if (!image) fail(path, "no <ImageData> element");
  const std::string_view extentText = attribute(image->attributes, "WholeExtent").value_or("");
  const std::optional<std::vector<double>> extent = parseReals(extentText, 6);
  if (!extent) fail(path, "WholeExtent must be 6 integers, not " + quote(extentText));
  auto field = [&](const char* name, std::size_t n, std::vector<double> fallback) {
    const std::optional<std::string_view> text = attribute(image->attributes, name);
    if (!text) return fallback;
    const std::optional<std::vector<double>> values = parseReals(*text, n);
    if (!values) fail(path, std::string(name) + " must be " + std::to_string(n) + " finite numbers, not " + quote(*text));
    return *values;
  };
  const std::vector<double> origin = field("Origin", 3, {0, 0, 0});
  const std::vector<double> spacing = field("Spacing", 3, {1, 1, 1});
  const std::vector<double> d = field("Direction", 9, {1, 0, 0, 0, 1, 0, 0, 0, 1});
  v.origin = {origin[0], origin[1], origin[2]};
  v.spacing = {spacing[0], spacing[1], spacing[2]};
  for (int a = 0; a < 3; ++a) {
    const double lo = (*extent)[2 * a], hi = (*extent)[2 * a + 1];
    if (std::abs(lo) > 1e9 || std::abs(hi) > 1e9 || lo != std::floor(lo) || hi != std::floor(hi))
      fail(path, "WholeExtent must be 6 integers, not " + quote(extentText));
    v.dims[a] = int(hi - lo + 1);
    v.axes[a] = {d[a], d[3 + a], d[6 + a]};  // Direction is row-major: the axes are its columns
    v.origin = v.origin + v.axes[a] * (lo * (a == 0 ? v.spacing.x : a == 1 ? v.spacing.y : v.spacing.z));
  }
  checkGrid(path, v);

  const std::optional<Tag> piece = findTag(xml, "Piece");
  if (!piece) fail(path, "no <Piece> element");
  if (findTag(xml, "Piece", piece->end)) fail(path, "several <Piece> elements: only single-piece files are read");
  const std::optional<std::string_view> pieceExtent = attribute(piece->attributes, "Extent");
  if (pieceExtent && parseReals(*pieceExtent, 6) != extent)
    fail(path, "the piece's Extent " + quote(*pieceExtent) + " differs from WholeExtent: only whole pieces are read");
}

}  // namespace

Volume readVtkImage(const std::string& path, std::string_view bytes) {
  const std::size_t appendedAt = bytes.find("<AppendedData");
  const std::string_view xml = bytes.substr(0, appendedAt);
  const Encoding encoding = fileEncoding(path, xml);
  Volume v;
  readGrid(path, xml, v);

  const std::optional<Tag> pointData = findTag(xml, "PointData");
  if (!pointData || pointData->selfClosing) fail(path, "no point data: a volume's samples are PointData");
  const std::size_t pointEnd = std::min(xml.find("</PointData>", pointData->end), xml.size());
  const std::string_view scalars = attribute(pointData->attributes, "Scalars").value_or("");
  std::optional<Tag> array;
  for (std::optional<Tag> a = findTag(xml, "DataArray", pointData->end); a && a->end <= pointEnd;
       a = findTag(xml, "DataArray", a->end)) {
    if (scalars.empty() || attribute(a->attributes, "Name") == scalars) {
      array = a;
      break;
    }
  }
  if (!array) fail(path, scalars.empty() ? "no DataArray in PointData" : "no point data array named " + quote(scalars));
  const std::string_view typeName = attribute(array->attributes, "type").value_or("");
  const std::optional<SampleType> type = sampleTypeIn(kXmlTypes, typeName);
  if (!type) fail(path, "unsupported DataArray type " + quote(typeName) + " (supported: " + listed(kXmlTypes) + ")");
  const std::string_view components = attribute(array->attributes, "NumberOfComponents").value_or("1");
  if (components != "1")
    fail(path, "DataArray with " + std::string(components) + " components: only scalar arrays are read");

  const std::size_t count = v.voxelCount();
  const std::size_t expected = count * std::size_t(sampleSize(*type));
  const std::string_view format = attribute(array->attributes, "format").value_or("ascii");
  const std::size_t close = std::min(xml.find("</DataArray>", array->end), xml.size());
  const std::string_view inlineText = array->selfClosing ? std::string_view() : xml.substr(array->end, close - array->end);
  std::string data;
  if (format == "ascii") {
    v.values = parseAsciiSamples(path, inlineText, count, false);
  } else if (format == "binary") {
    data = arrayBytes(path, decodeBase64(path, inlineText), encoding, expected);
  } else if (format == "appended") {
    const std::optional<Tag> appended =
        appendedAt == std::string_view::npos ? std::nullopt : findTag(bytes, "AppendedData", appendedAt);
    if (!appended) fail(path, "the DataArray is appended but the file has no <AppendedData>");
    const std::size_t underscore = bytes.find('_', appended->end);
    if (underscore == std::string_view::npos) fail(path, "truncated: <AppendedData> has no '_' before its data");
    const std::optional<long long> offset = parseInteger(attribute(array->attributes, "offset").value_or(""));
    const std::string_view rest = bytes.substr(underscore + 1);
    if (!offset || *offset < 0 || std::size_t(*offset) > rest.size())
      fail(path, "the DataArray's offset is missing or past the end of the appended data");
    const std::string_view blob = rest.substr(std::size_t(*offset));
    const std::string_view how = attribute(appended->attributes, "encoding").value_or("raw");
    if (how == "raw") data = arrayBytes(path, blob, encoding, expected);
    else if (how == "base64") data = arrayBytes(path, decodeBase64(path, blob.substr(0, blob.find('<'))), encoding, expected);
    else fail(path, "unknown AppendedData encoding " + quote(how) + " (raw or base64)");
  } else {
    fail(path, "unknown DataArray format " + quote(format) + " (ascii, binary or appended)");
  }
  if (format != "ascii") v.values = decodeSamples(data, *type, encoding.bigEndian, count);
  v.sampleType = sampleTypeName(*type);
  return v;
}

}  // namespace photic::volume_io
