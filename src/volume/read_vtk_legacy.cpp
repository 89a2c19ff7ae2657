// Legacy VTK files (.vtk) holding DATASET STRUCTURED_POINTS: the version
// line, a title, ASCII or BINARY, the grid (DIMENSIONS, ORIGIN, SPACING or
// its old name ASPECT_RATIO), then POINT_DATA with one SCALARS array. BINARY
// samples are big-endian, as VTK has always written them. Sections after
// the scalars (more arrays, VTK 5's METADATA) are left unread.
#include <algorithm>

#include "readers.h"
#include "samples.h"

namespace photic::volume_io {

namespace {

constexpr SampleTypeNames kLegacyTypes = {"unsigned_char", "char", "unsigned_short", "short",
                                          "unsigned_int",  "int",  "float",          "double"};

// The next line with something on it, or an InputError saying what was expected.
std::string_view nextLine(const std::string& path, LineCursor& lines, const char* expected) {
  while (const std::optional<std::string_view> line = lines.line())
    if (!trim(*line).empty()) return trim(*line);
  fail(path, std::string("truncated legacy VTK header: it ends before ") + expected);
}

}  // namespace

Volume readVtkLegacy(const std::string& path, std::string_view bytes) {
  LineCursor lines{bytes};
  const std::optional<std::string_view> version = lines.line();
  if (!version || lower(*version).rfind("# vtk datafile version", 0) != 0)
    fail(path, "not a legacy VTK file (the first line is not '# vtk DataFile Version x.y')");
  lines.line();  // the title, free text
  const std::string encoding = lower(nextLine(path, lines, "ASCII or BINARY"));
  if (encoding != "ascii" && encoding != "binary")
    fail(path, "the third line must be ASCII or BINARY, not " + quote(encoding));
  const std::string_view dataset = nextLine(path, lines, "DATASET");
  const std::vector<std::string_view> dw = words(dataset);
  if (dw.size() != 2 || lower(dw[0]) != "dataset") fail(path, "expected 'DATASET STRUCTURED_POINTS', found " + quote(dataset));
  if (lower(dw[1]) != "structured_points")
    fail(path, "DATASET " + std::string(dw[1]) + " is not a volume: only STRUCTURED_POINTS is read");

  Volume v;
  bool haveDims = false;
  std::optional<long long> points;
  while (!points) {
    const std::string_view line = nextLine(path, lines, "POINT_DATA");
    const std::size_t space = line.find_first_of(" \t");
    const std::string key = lower(line.substr(0, space));
    const std::string_view rest = space == std::string_view::npos ? std::string_view() : line.substr(space);
    if (key == "dimensions") {
      v.dims = dimsField(path, "DIMENSIONS", rest);
      haveDims = true;
    } else if (key == "spacing" || key == "aspect_ratio") {
      v.spacing = vectorField(path, key == "spacing" ? "SPACING" : "ASPECT_RATIO", rest);
    } else if (key == "origin") {
      v.origin = vectorField(path, "ORIGIN", rest);
    } else if (key == "point_data") {
      points = parseInteger(trim(rest));
      if (!points) fail(path, "POINT_DATA must be a count, not " + quote(rest));
    } else if (key == "cell_data") {
      fail(path, "CELL_DATA before POINT_DATA: only point scalars are read");
    } else {
      fail(path, "unexpected line in the STRUCTURED_POINTS header: " + quote(line));
    }
  }
  if (!haveDims) fail(path, "the STRUCTURED_POINTS header has no DIMENSIONS");
  checkGrid(path, v);
  const std::size_t count = v.voxelCount();
  if (std::size_t(*points) != count)
    fail(path, "POINT_DATA " + std::to_string(*points) + " does not match DIMENSIONS (" + std::to_string(count) +
                   " points)");

  const std::string_view scalars = nextLine(path, lines, "SCALARS");
  const std::vector<std::string_view> sw = words(scalars);
  if (sw.empty() || lower(sw[0]) != "scalars")
    fail(path, "expected a SCALARS array after POINT_DATA, found " + quote(scalars));
  if (sw.size() < 3 || sw.size() > 4) fail(path, "expected 'SCALARS name type [components]', found " + quote(scalars));
  const std::optional<SampleType> type = sampleTypeIn(kLegacyTypes, lower(sw[2]));
  if (!type) fail(path, "unsupported SCALARS type " + quote(sw[2]) + " (supported: " + listed(kLegacyTypes) + ")");
  if (sw.size() == 4 && sw[3] != "1")
    fail(path, "SCALARS with " + std::string(sw[3]) + " components: only one component is read");
  std::size_t dataStart = lines.next;
  LineCursor peek = lines;
  const std::optional<std::string_view> table = peek.line();
  if (table && lower(trim(*table)).rfind("lookup_table", 0) == 0) dataStart = peek.next;
  const std::string_view data = bytes.substr(std::min(dataStart, bytes.size()));

  if (encoding == "ascii") {
    v.values = parseAsciiSamples(path, data, count, true);
  } else {
    const std::size_t expected = count * std::size_t(sampleSize(*type));
    v.values = decodeExactly(path, data.substr(0, expected), *type, true, count);
  }
  v.sampleType = sampleTypeName(*type);
  return v;
}

}  // namespace photic::volume_io
