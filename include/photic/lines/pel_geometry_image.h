// PELs computed in geometry-image space (SPEC §1.6): the illumination f on
// each chart's texels, its derivative chain by finite differences with the
// conformal scale σ compensated (a 3D gradient is the grid gradient over σ),
// the zero set of D_w|∇f| by marching squares, maxima only, traced and
// mapped back onto the surface through the texels' positions. The result is
// a LineSet like the mesh PELs' (strength, threshold, visibility, output).
#pragma once
#include "photic/core/Camera.h"
#include "photic/geometry/geometry_image.h"
#include "photic/lighting/illumination.h"
#include "photic/lines/LineSet.h"
#include "photic/lines/pel.h"

namespace photic {

class Geometry;

// The per-texel fields of one chart (tests and the GUI's debug view read
// them): f, g = |∇f| (3D), h = D_w|∇f| (3D) and the maxima test D_w h.
struct GridPelFields {
  std::vector<double> f, g, h, test;
  std::vector<std::uint8_t> valid;  // the derivative stencil found valid texels
};
GridPelFields gridPelFields(const GeometryImageChart& chart, const Geometry& geometry, const PreparedLights& lights,
                            const Camera& camera, double minGradient = 1e-9);

// Lines on `image` (built from `geometry`'s mesh). Auxiliary lights light
// the texels of their regions (each texel takes the region of its face's
// nearest corner) with their own function, differentiated on its own, as the
// mesh PELs do (SPEC 1.2).
LineSet photicExtremumLinesOnGeometryImage(const Geometry& geometry, const GeometryImage& image,
                                           const PreparedLights& lights, const Camera& camera,
                                           const PelParameters& params);

}  // namespace photic
