// PELs computed in geometry-image space (SPEC §1.6; docs/geometry-images-pel.md):
// the illumination f on each chart's texels, its derivative chain by finite
// differences with the conformal scale σ compensated (a 3D gradient is the
// grid gradient over σ), the zero set of D_w|∇f| by marching squares, maxima
// only, traced and mapped back onto the surface through the texels'
// positions. The result is a LineSet like the mesh PELs' (strength,
// threshold, visibility, output).
#pragma once
#include "photic/core/Camera.h"
#include "photic/geometry/geometry_image.h"
#include "photic/lighting/illumination.h"
#include "photic/lines/LineSet.h"
#include "photic/lines/pel.h"

namespace photic {

class Geometry;

// The per-texel fields of one chart (tests and the GUI's debug view read
// them), each from the function of the texel's own region: f, g = |∇f| (3D,
// 1/working length), h = D_w|∇f| (3D) and the maxima test D_w h.
//
// Derivatives are finite differences on the grid in texel units, central
// where both neighbours along an axis hold the quantity, one-sided where one
// does, undefined where none does; a texel's 3D gradient is its grid
// gradient over σ (exact for a conformal map, whose 3D gradient is the grid
// gradient rotated and scaled by 1/σ). So g = |∇_uv f|/σ, and with
// ŵ = ∇_uv f/|∇_uv f| (defined where g > minGradient), h = ∇_uv g·ŵ/σ and
// test = ∇_uv h·ŵ/σ. A quantity undefined at a texel is stored as 0.
struct GridPelFields {
  std::vector<double> f, g, h, test;
  // 1 where the whole chain reached the texel (f, g, w, h and test defined):
  // the texels a marching-squares cell may use as corners.
  std::vector<std::uint8_t> valid;
  // The texel's region: the region label (PreparedLights::vertexRegion) of
  // its face's corner with the largest barycentric weight; -1 = main light.
  std::vector<int> region;
};
GridPelFields gridPelFields(const GeometryImageChart& chart, const Geometry& geometry, const PreparedLights& lights,
                            const Camera& camera, double minGradient = 1e-9);

// Lines on `image` (built from `geometry`'s mesh). The main light is
// evaluated on every valid texel; an auxiliary light L on the texels of its
// region and every texel within 4 texels of them (Chebyshev distance: the
// reach of the chain f → g → h → test plus one cell), so each region's chain
// is differentiated with L's function alone, as the mesh PELs do (SPEC 1.2).
// A grid edge takes the function of the higher region label of its two
// texels (edgeRegion's rule), so both ends of a crossing compare one function.
//
// Per chart: the zero set of h by marching squares (cells whose four corners
// are valid; a cell with four crossings split by the sign of its bilinear
// centre), a crossing kept when the interpolated test is negative (a
// maximum) and its nearer texel is own, a segment drawn when both its
// crossings are kept; so a line stops at its last crossing inside the
// chart's own faces, within one cell of the seam, where the neighbouring
// chart's line takes over (the pieces are not joined). Crossings become line
// vertices by linear interpolation along their grid edge: position, normal
// (renormalised), g; face = the nearer texel's face. Charts run in parallel,
// each into its own list, joined in chart order (deterministic for any
// thread count); then strengths and params.threshold as the mesh PELs.
// The LineSet's type is LineType::Pel.
LineSet photicExtremumLinesOnGeometryImage(const Geometry& geometry, const GeometryImage& image,
                                           const PreparedLights& lights, const Camera& camera,
                                           const PelParameters& params);

}  // namespace photic
