// The data every line stage produces: 3D polylines on the surface with
// per-vertex attributes. Later stages (visibility, strokes, output) read it.
#pragma once
#include <string>
#include <vector>

#include "photic/core/vec.h"

namespace photic {

struct LineVertex {
  Vec3 position;          // on the surface, working space
  Vec3 normal;            // unit surface normal interpolated at the point
  double gradientMagnitude = 0;  // |∇f| (PEL) or the line type's own strength density
  int face = -1;          // a face the point lies on (the face of the following segment)
  // The line runs along a mesh edge here (boundaries, creases, mesh contours,
  // smooth contours on creases): the point lies on that edge's one or two flat
  // faces, not on the smooth surface, and visibility judges it by them
  // (SurfaceTest::alongEdges, docs/visibility.md). Per vertex because one
  // line set can hold both kinds (smooth contours).
  bool alongEdge = false;
};

struct Polyline {
  std::vector<LineVertex> vertices;
  bool closed = false;     // the last vertex joins the first
  double strength = 0;     // ∫ |∇f| ds (SPEC 1.4 step 7), or the type's analogue
};

// Line types; their names are used in the scene file, on the command line
// and as SVG layer names. Only the types the pipeline can extract are
// offered to users (see lineTypeFromString).
enum class LineType {
  Pel,
  Contour,
  MeshContour,
  Boundary,
  Crease,
  SuggestiveContour,
  SuggestiveHighlight,
  PrincipalHighlight,
  Ridge,
  Valley,
  ApparentRidge,
  Isophote,
  MeanCurvatureZero,
  GaussianCurvatureZero,
  PelGeometryImage,  // PELs computed on a geometry image (SPEC §1.6)
};

struct LineSet {
  LineType type = LineType::Pel;
  std::vector<Polyline> lines;
  // The absolute strength threshold that was applied (0 when none), and how
  // many lines were found before it was applied.
  double threshold = 0;
  std::size_t candidates = 0;

  std::size_t vertexCount() const;
  double totalLength() const;  // working-space units
};

// One past the last LineType: a new type goes last in the enum and here.
inline constexpr int kLineTypeCount = int(LineType::PelGeometryImage) + 1;

std::string toString(LineType type);  // "pel", "contours", "mesh-contours", ...
// Only the available types (extract.h) parse; throws ParameterError otherwise.
LineType lineTypeFromString(const std::string& s);

// Length of a polyline (including the closing segment of a loop), and the
// summed length of several.
double polylineLength(const Polyline& line);
double totalLength(const std::vector<Polyline>& lines);

}  // namespace photic
