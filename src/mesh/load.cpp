// loadMesh: file checks, reading through OpenMesh's IO layer, then cleaning
// (clean.cpp) and normalisation into the unit bounding sphere.
//
// For OBJ/OFF/PLY/STL we hand OpenMesh a BaseImporter that only records the
// polygon soup. OpenMesh's own add_face silently drops or rewires faces that
// would make its half-edge structure non-manifold; we want to see every face
// so that cleanPolygonSoup can count and repair such configurations itself.
// The OM reader needs a real kernel (OM 2.0 stores half-edge topology), so OM
// files go through a double-precision PolyMesh instead; they were written by
// OpenMesh and are therefore already in a form its add_face accepts.
#include <OpenMesh/Core/IO/MeshIO.hh>  // must precede the kernel headers
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/System/omstream.hh>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <mutex>
#include <optional>
#include <sstream>

#include "photic/core/error.h"
#include "photic/mesh/load.h"
#include "photic/mesh/reorder.h"

namespace photic {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& problem) {
  throw InputError(path + ": " + problem);
}

// Collects positions and polygon index lists, nothing else. Handles are plain
// indices into the soup, so an out-of-range index reaches cleanPolygonSoup
// unchanged and is reported there.
class SoupImporter final : public OpenMesh::IO::BaseImporter {
 public:
  using VertexHandle = OpenMesh::VertexHandle;
  using FaceHandle = OpenMesh::FaceHandle;
  using HalfedgeHandle = OpenMesh::HalfedgeHandle;
  using EdgeHandle = OpenMesh::EdgeHandle;

  SoupImporter(PolygonSoup& soup, std::size_t maxTriangles)
      : soup_(soup), maxTriangles_(maxTriangles) {}

  // Triangles the file would yield after fan triangulation, counted even past
  // the limit so that the error message can say how many there are.
  std::size_t triangleCount() const { return triangles_; }
  bool overLimit() const { return triangles_ > maxTriangles_; }

  VertexHandle add_vertex(const OpenMesh::Vec3f& p) override { return push({p[0], p[1], p[2]}); }
  VertexHandle add_vertex(const OpenMesh::Vec3d& p) override { return push({p[0], p[1], p[2]}); }
  VertexHandle add_vertex() override { return push({0, 0, 0}); }
  HalfedgeHandle add_edge(VertexHandle, VertexHandle) override { return HalfedgeHandle(); }

  FaceHandle add_face(const VHandles& corners) override {
    if (corners.size() >= 3) triangles_ += corners.size() - 2;
    // Past the limit we stop storing: loadMesh throws anyway, and a huge file
    // must not exhaust memory first.
    if (overLimit()) return FaceHandle();
    // Triangles go to the allocation-free list until the first other polygon;
    // from then on everything goes to `polygons`, so file order is kept.
    if (corners.size() == 3 && soup_.polygons.empty()) {
      soup_.triangles.push_back({corners[0].idx(), corners[1].idx(), corners[2].idx()});
    } else {
      if (soup_.polygons.empty()) {
        soup_.polygons.reserve(soup_.triangles.size() + 1);
        for (const auto& t : soup_.triangles) soup_.polygons.push_back({t[0], t[1], t[2]});
        soup_.triangles.clear();
      }
      std::vector<int>& poly = soup_.polygons.emplace_back();
      poly.reserve(corners.size());
      for (VertexHandle vh : corners) poly.push_back(vh.idx());
    }
    return FaceHandle(static_cast<int>(n_faces() - 1));
  }
  FaceHandle add_face(HalfedgeHandle) override { return FaceHandle(); }

  void set_point(VertexHandle vh, const OpenMesh::Vec3f& p) override {
    if (vh.is_valid() && static_cast<std::size_t>(vh.idx()) < soup_.positions.size())
      soup_.positions[vh.idx()] = {p[0], p[1], p[2]};
  }

  // Attributes the pipeline does not use: accepted and dropped.
  void add_face_texcoords(FaceHandle, VertexHandle, const std::vector<OpenMesh::Vec2f>&) override {}
  void add_face_texcoords(FaceHandle, VertexHandle, const std::vector<OpenMesh::Vec3f>&) override {}
  void set_face_texindex(FaceHandle, int) override {}
  void set_halfedge(VertexHandle, HalfedgeHandle) override {}
  void set_normal(VertexHandle, const OpenMesh::Vec3f&) override {}
  void set_normal(VertexHandle, const OpenMesh::Vec3d&) override {}
  void set_color(VertexHandle, const OpenMesh::Vec3uc&) override {}
  void set_color(VertexHandle, const OpenMesh::Vec4uc&) override {}
  void set_color(VertexHandle, const OpenMesh::Vec3f&) override {}
  void set_color(VertexHandle, const OpenMesh::Vec4f&) override {}
  void set_texcoord(VertexHandle, const OpenMesh::Vec2f&) override {}
  void set_status(VertexHandle, const OpenMesh::Attributes::StatusInfo&) override {}
  void set_next(HalfedgeHandle, HalfedgeHandle) override {}
  void set_face(HalfedgeHandle, FaceHandle) override {}
  void request_face_texcoords2D() override {}
  void set_texcoord(HalfedgeHandle, const OpenMesh::Vec2f&) override {}
  void set_texcoord(VertexHandle, const OpenMesh::Vec3f&) override {}
  void set_texcoord(HalfedgeHandle, const OpenMesh::Vec3f&) override {}
  void set_status(HalfedgeHandle, const OpenMesh::Attributes::StatusInfo&) override {}
  void set_color(EdgeHandle, const OpenMesh::Vec3uc&) override {}
  void set_color(EdgeHandle, const OpenMesh::Vec4uc&) override {}
  void set_color(EdgeHandle, const OpenMesh::Vec3f&) override {}
  void set_color(EdgeHandle, const OpenMesh::Vec4f&) override {}
  void set_status(EdgeHandle, const OpenMesh::Attributes::StatusInfo&) override {}
  void set_normal(FaceHandle, const OpenMesh::Vec3f&) override {}
  void set_normal(FaceHandle, const OpenMesh::Vec3d&) override {}
  void set_color(FaceHandle, const OpenMesh::Vec3uc&) override {}
  void set_color(FaceHandle, const OpenMesh::Vec4uc&) override {}
  void set_color(FaceHandle, const OpenMesh::Vec3f&) override {}
  void set_color(FaceHandle, const OpenMesh::Vec4f&) override {}
  void set_status(FaceHandle, const OpenMesh::Attributes::StatusInfo&) override {}
  void add_texture_information(int, std::string) override {}

  void reserve(unsigned nV, unsigned, unsigned nF) override {
    // A corrupt header can claim billions of elements; reserve only what a
    // sane file of that kind could hold and let the vectors grow past it.
    const unsigned cap = 1u << 24;
    soup_.positions.reserve(std::min(nV, cap));
    soup_.triangles.reserve(std::min(nF, cap));
  }
  std::size_t n_vertices() const override { return soup_.positions.size(); }
  std::size_t n_faces() const override {
    return soup_.polygons.size() + soup_.triangles.size();
  }
  std::size_t n_edges() const override { return 0; }

 private:
  VertexHandle push(Vec3 p) {
    soup_.positions.push_back(p);
    return VertexHandle(static_cast<int>(soup_.positions.size() - 1));
  }

  PolygonSoup& soup_;
  std::size_t maxTriangles_;
  std::size_t triangles_ = 0;
};

struct DoubleTraits : OpenMesh::DefaultTraitsDouble {};
using DoublePolyMesh = OpenMesh::PolyMesh_ArrayKernelT<DoubleTraits>;

// OpenMesh reports through its own global streams; our callers get exactly
// one message (the InputError), so they are switched off once for good.
void silenceOpenMesh() {
  static std::once_flag once;
  std::call_once(once, [] {
    ::omerr().disable();
    ::omlog().disable();
    ::omout().disable();
  });
}

// ---- PLY header check -------------------------------------------------------
// OpenMesh's binary PLY reader does not notice a file that ends early: it
// returns the garbage (or zeros) it read past the end. We therefore walk the
// binary payload ourselves, as the header describes it, before reading.

struct PlyProperty {
  bool isList = false;
  int size = 0;       // scalar size, or size of each list item
  int countSize = 0;  // size of the list length field
};
struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
};
struct PlyHeader {
  std::string format;
  std::vector<PlyElement> elements;
  std::size_t dataOffset = 0;
};

int plyTypeSize(const std::string& t) {
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
  if (t == "int" || t == "uint" || t == "int32" || t == "uint32" || t == "float" ||
      t == "float32")
    return 4;
  if (t == "double" || t == "float64") return 8;
  return 0;
}

PlyHeader parsePlyHeader(const std::string& path, const std::string& bytes) {
  PlyHeader h;
  std::size_t pos = 0;
  bool first = true;
  while (true) {
    const std::size_t eol = bytes.find('\n', pos);
    if (eol == std::string::npos) fail(path, "malformed PLY header (no 'end_header' line)");
    std::string line = bytes.substr(pos, eol - pos);
    pos = eol + 1;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream in(line);
    std::string word;
    in >> word;
    if (first) {
      if (word != "ply") fail(path, "not a PLY file (it does not start with 'ply')");
      first = false;
    } else if (word == "format") {
      in >> h.format;
    } else if (word == "element") {
      PlyElement e;
      if (!(in >> e.name >> e.count)) fail(path, "malformed PLY header line '" + line + "'");
      h.elements.push_back(e);
    } else if (word == "property") {
      if (h.elements.empty()) fail(path, "malformed PLY header (property before any element)");
      PlyProperty p;
      std::string type;
      in >> type;
      if (type == "list") {
        std::string countType, itemType;
        in >> countType >> itemType;
        p.isList = true;
        p.countSize = plyTypeSize(countType);
        p.size = plyTypeSize(itemType);
        if (p.countSize == 0 || p.size == 0)
          fail(path, "malformed PLY header line '" + line + "'");
      } else {
        p.size = plyTypeSize(type);
        if (p.size == 0) fail(path, "unknown PLY property type in '" + line + "'");
      }
      h.elements.back().properties.push_back(p);
    } else if (word == "end_header") {
      h.dataOffset = pos;
      return h;
    }
  }
}

std::uint64_t readUnsigned(const unsigned char* p, int size, bool bigEndian) {
  std::uint64_t v = 0;
  for (int i = 0; i < size; ++i) {
    const int byte = bigEndian ? i : size - 1 - i;
    v = (v << 8) | p[byte];
  }
  return v;
}

std::string readBytes(const std::string& path, std::size_t limit) {
  std::ifstream in(path, std::ios::binary);
  std::string bytes(limit, '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(limit));
  bytes.resize(static_cast<std::size_t>(in.gcount()));
  return bytes;
}

void checkPly(const std::string& path) {
  // Headers are short; read the whole payload only for binary files.
  const PlyHeader h = parsePlyHeader(path, readBytes(path, 1 << 16));
  const bool little = h.format == "binary_little_endian";
  const bool big = h.format == "binary_big_endian";
  if (h.format == "ascii") return;  // the ASCII reader fails on short files by itself
  if (!little && !big) fail(path, "unknown PLY format '" + h.format + "'");
  // Only list lengths need reading; they are fetched through a 1 MiB window
  // rather than loading a file of possibly hundreds of megabytes.
  const std::uint64_t end = fs::file_size(path);
  std::ifstream in(path, std::ios::binary);
  std::vector<unsigned char> window(1 << 20);
  std::uint64_t windowStart = 0, windowLen = 0;
  auto bytesAt = [&](std::uint64_t offset, int n) {
    if (offset < windowStart || offset + n > windowStart + windowLen) {
      in.clear();
      in.seekg(static_cast<std::streamoff>(offset));
      in.read(reinterpret_cast<char*>(window.data()), static_cast<std::streamsize>(window.size()));
      windowStart = offset;
      windowLen = static_cast<std::uint64_t>(in.gcount());
    }
    return window.data() + (offset - windowStart);
  };
  std::uint64_t at = h.dataOffset;
  for (const PlyElement& e : h.elements) {
    std::uint64_t rowSize = 0;
    bool fixed = true;
    for (const PlyProperty& p : e.properties) {
      if (p.isList) fixed = false;
      else rowSize += p.size;
    }
    auto truncated = [&] {
      fail(path, "truncated binary PLY: the header declares " + std::to_string(e.count) + " " +
                     e.name + " elements but the file ends inside them (" +
                     std::to_string(end) + " bytes)");
    };
    if (fixed) {
      // Overflow-safe: count * rowSize > end - at.
      if (rowSize > 0 && e.count > (end - at) / rowSize) truncated();
      at += e.count * rowSize;
      continue;
    }
    for (std::uint64_t r = 0; r < e.count; ++r) {
      for (const PlyProperty& p : e.properties) {
        if (!p.isList) {
          if (end - at < static_cast<std::uint64_t>(p.size)) truncated();
          at += p.size;
          continue;
        }
        if (end - at < static_cast<std::uint64_t>(p.countSize)) truncated();
        const std::uint64_t n = readUnsigned(bytesAt(at, p.countSize), p.countSize, big);
        at += p.countSize;
        if (n > (end - at) / p.size) truncated();
        at += n * p.size;
      }
    }
  }
}

// ---- OBJ and OFF vertex check ------------------------------------------------
// OpenMesh's text readers do not report a vertex line whose coordinates are not
// finite numbers ("nan", "inf", "1e999", a missing value): the OBJ reader drops
// the line, shifting every later index, and the OFF reader reads on out of
// step. Either would surface as a misleading error later, so we scan the
// vertex lines first and name the offending line.

struct Line {
  std::size_t number;  // 1-based
  std::string text;
};

// Non-empty lines without '#' comments, trimmed.
std::vector<Line> dataLines(const std::string& bytes) {
  std::vector<Line> lines;
  std::size_t pos = 0, number = 0;
  while (pos < bytes.size()) {
    std::size_t eol = bytes.find('\n', pos);
    if (eol == std::string::npos) eol = bytes.size();
    ++number;
    std::string t = bytes.substr(pos, eol - pos);
    pos = eol + 1;
    t = t.substr(0, t.find('#'));
    const std::size_t a = t.find_first_not_of(" \t\r"), b = t.find_last_not_of(" \t\r");
    if (a != std::string::npos) lines.push_back({number, t.substr(a, b - a + 1)});
  }
  return lines;
}

// Parses the first three numbers of `s` (after skipping `skip` characters).
bool threeFinite(const std::string& s, std::size_t skip) {
  const char* p = s.c_str() + skip;
  for (int k = 0; k < 3; ++k) {
    char* end = nullptr;
    const double d = std::strtod(p, &end);
    if (end == p || !std::isfinite(d)) return false;
    p = end;
  }
  return true;
}

[[noreturn]] void badVertexLine(const std::string& path, const Line& l) {
  fail(path, "line " + std::to_string(l.number) + ": vertex '" + l.text +
                 "' has a non-finite or unparsable coordinate");
}

void checkObj(const std::string& path) {
  for (const Line& l : dataLines(readBytes(path, static_cast<std::size_t>(fs::file_size(path)))))
    if (l.text.size() > 1 && l.text[0] == 'v' && (l.text[1] == ' ' || l.text[1] == '\t') &&
        !threeFinite(l.text, 1))
      badVertexLine(path, l);
}

void checkOff(const std::string& path) {
  const auto lines = dataLines(readBytes(path, static_cast<std::size_t>(fs::file_size(path))));
  if (lines.empty()) return;  // the reader reports it
  std::istringstream head(lines[0].text);
  std::string magic;
  head >> magic;
  // Only the plain 3D variants (OFF, COFF, NOFF, STOFF, ...); binary and
  // n-dimensional files are left to the reader.
  if (magic.size() < 3 || magic.substr(magic.size() - 3) != "OFF" || magic[0] == '4' ||
      magic[0] == 'n' || lines[0].text.find("BINARY") != std::string::npos)
    return;
  std::size_t next = 1;
  long long nv = -1, nf = -1;
  if (!(head >> nv >> nf)) {
    if (lines.size() < 2) fail(path, "truncated OFF: no vertex and face counts");
    std::istringstream counts(lines[1].text);
    if (!(counts >> nv >> nf) || nv < 0 || nf < 0)
      fail(path, "malformed OFF header: expected vertex and face counts, got '" + lines[1].text + "'");
    next = 2;
  }
  const std::size_t available = lines.size() - next;
  if (static_cast<std::size_t>(nv + nf) > available)
    fail(path, "truncated OFF: the header declares " + std::to_string(nv) + " vertices and " +
                   std::to_string(nf) + " faces but the file has only " +
                   std::to_string(available) + " data lines");
  for (long long i = 0; i < nv; ++i)
    if (!threeFinite(lines[next + i].text, 0)) badVertexLine(path, lines[next + i]);
}

// ---- reading ----------------------------------------------------------------

std::string lowerExtension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

void checkFile(const std::string& path) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (!fs::exists(st)) fail(path, "file not found");
  if (fs::is_directory(st)) fail(path, "is a directory, not a mesh file");
  if (!fs::is_regular_file(st)) fail(path, "is not a regular file");
  const std::string ext = lowerExtension(path);
  if (ext != ".obj" && ext != ".off" && ext != ".ply" && ext != ".stl" && ext != ".om")
    fail(path, "unknown mesh format '" + ext + "' (supported: .obj .off .ply .stl .om)");
  if (fs::file_size(path, ec) == 0) fail(path, "file is empty");
  std::ifstream probe(path, std::ios::binary);
  if (!probe) fail(path, "cannot be opened for reading");
}

PolygonSoup readOm(const std::string& path) {
  DoublePolyMesh m;
  OpenMesh::IO::Options opt;
  if (!OpenMesh::IO::read_mesh(m, path, opt)) fail(path, "could not parse the file as OM");
  PolygonSoup soup;
  soup.positions.reserve(m.n_vertices());
  for (auto v : m.vertices()) {
    const auto& p = m.point(v);
    soup.positions.push_back({p[0], p[1], p[2]});
  }
  soup.polygons.reserve(m.n_faces());
  for (auto f : m.faces()) {
    std::vector<int>& poly = soup.polygons.emplace_back();
    for (auto v : m.fv_range(f)) poly.push_back(v.idx());
  }
  return soup;
}

// The serialisation lock: OpenMesh's IOManager and readers are singletons with
// mutable state, so concurrent reads must not overlap.
std::mutex& ioMutex() {
  static std::mutex m;
  return m;
}

}  // namespace

LoadedMesh loadMesh(const std::string& path, const MeshLoadOptions& options) {
  checkFile(path);
  const std::string ext = lowerExtension(path);
  std::string format = ext.substr(1);
  std::transform(format.begin(), format.end(), format.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  if (ext == ".ply") checkPly(path);
  if (ext == ".obj") checkObj(path);
  if (ext == ".off") checkOff(path);

  PolygonSoup soup;
  std::size_t triangles = 0;
  {
    std::lock_guard<std::mutex> lock(ioMutex());
    silenceOpenMesh();
    if (ext == ".om") {
      soup = readOm(path);
      for (const auto& p : soup.polygons) triangles += p.size() >= 3 ? p.size() - 2 : 0;
    } else {
      SoupImporter importer(soup, options.maxFaces);
      OpenMesh::IO::Options opt;
      const bool ok = OpenMesh::IO::IOManager().read(path, importer, opt);
      triangles = importer.triangleCount();
      if (!ok && !importer.overLimit()) fail(path, "could not parse the file as " + format);
    }
  }
  if (triangles > options.maxFaces)
    fail(path, "too many faces: " + std::to_string(triangles) + " triangles exceed the limit of " +
                   std::to_string(options.maxFaces));
  if (soup.polygons.empty() && soup.triangles.empty())
    fail(path, soup.positions.empty()
                   ? "no vertices or faces found (not a valid " + format + " file?)"
                   : "no faces found (" + std::to_string(soup.positions.size()) + " vertices only)");

  LoadedMesh out;
  out.path = path;
  out.mesh = cleanPolygonSoup(soup, path, options.clean, &out.report);
  if (options.reorder) reorderForLocality(out.mesh);
  if (options.normalize) {
    out.transform = unitSphereTransform(out.mesh);
    applyTransform(out.mesh, out.transform);
  }
  return out;
}

}  // namespace photic
