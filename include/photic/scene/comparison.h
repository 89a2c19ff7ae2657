// The comparison sheet (`photic-render INPUT --compare`): the shaded model and
// each line type of one view side by side, each panel named, as the
// dissertation's comparison figures show PELs next to the classic feature
// lines (SPEC 2). docs/comparison-sheet.md gives the choices made here.
#pragma once
#include <string>
#include <vector>

#include "photic/lines/LineSet.h"
#include "photic/output/sheet.h"
#include "photic/scene/Scene.h"
#include "photic/scene/pipeline.h"

namespace photic {

struct ComparisonSheetOptions {
  int panelWidth = 512, panelHeight = 512;  // every panel is rendered at this size (1..16384)
  int columns = 0;                          // 0 = near-square grid (sheetLayout)
  // The line panels, in this order. Empty: comparisonLineTypes(), i.e. every
  // scene line type but mesh contours.
  std::vector<LineType> lineTypes;
  // The line panels are drawn over the shaded panel's image faded toward
  // white: 0 = pure white behind the lines, 1 = the full shading. A trace of
  // shading lets the silhouette read in panels whose lines do not draw it
  // (ridges, isophotes, ...) without competing with the lines.
  double backdropStrength = 0.2;
  SheetStyle style;
};

// The default line panels: every type of sceneLineTypes() except
// MeshContour (the same silhouette as Contour, drawn along mesh edges), PEL
// and contours first, then the others roughly by the order of their
// definition (SPEC 2: view-dependent lines, then view-independent ones).
std::vector<LineType> comparisonLineTypes();

// The name a panel shows: "PEL", "contours", "suggestive contours", ...
std::string comparisonLabel(LineType type);

// The panels of the sheet, shaded model first, then one per line type in the
// order asked for. Each line panel renders a copy of the scene with only that
// type enabled (its colour, threshold and trim kept) at the panel size,
// through `session`, so mesh, geometry and BVH are loaded and built once. A
// line type that fails on this mesh (ParameterError) gives a blank panel with
// the note "failed: <message>" instead of failing the sheet; a type that finds
// nothing in this view notes "no lines in this view". Throws InputError (the
// mesh) and ParameterError for bad options (panel size, a type that is not
// available, a type asked for twice) or a scene that does not fit the mesh.
std::vector<SheetPanel> renderComparisonPanels(RenderSession& session, const Scene& scene,
                                               const ComparisonSheetOptions& options = {});

// composeSheet(renderComparisonPanels(...), options.columns, options.style).
RasterImage renderComparisonSheet(RenderSession& session, const Scene& scene,
                                  const ComparisonSheetOptions& options = {});

}  // namespace photic
