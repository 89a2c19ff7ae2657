// Shaded renders of the mesh without OpenGL: a deterministic software
// rasteriser (z-buffer, perspective-correct normals, supersampling) whose
// pixel mapping is exactly Projector's, so the line drawing of the output
// module lies on the shading it is composited with. SPEC 2 (shading styles);
// docs/shading.md gives the formulas.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "photic/core/Camera.h"
#include "photic/core/RasterImage.h"
#include "photic/core/vec.h"
#include "photic/geometry/Geometry.h"
#include "photic/lighting/lights.h"

namespace photic {

enum class ShadingStyle {
  Lambert,     // max(0, n·l) · base (n·l itself is unclamped until display)
  Toon,        // n·l quantised into toonBands bands
  Gooch,       // cool-to-warm blend by (1 + n·l)/2 (Gooch et al. 1998)
  Hemisphere,  // sky/ground blend by (1 + n·up)/2
  FlatWhite,   // the silhouette filled white: a mask for the lines
};

std::string toString(ShadingStyle style);
// Parses "lambert", "toon", "gooch", "hemisphere" or "flat"; throws ParameterError otherwise.
ShadingStyle shadingStyleFromString(const std::string& s);

// Colours are display values in [0,1] (no gamma conversion), as r, g, b.
struct ShadingParameters {
  ShadingStyle style = ShadingStyle::Lambert;
  Vec3 baseColor{1, 1, 1};

  // The light the styles use for n·l: the PEL main light (SPEC 1.2), so the
  // shading shows the same illumination the lines are extracted from, unless
  // lightDirection is non-zero: then a fixed directional light, with
  // lightDirection pointing from the surface toward it (world space).
  MainLight light = MainLight::Headlight;
  Vec3 lightDirection{0, 0, 0};
  // Lambert and toon: shade = ambient + (1 - ambient) · max(0, n·l).
  double ambient = 0;

  int toonBands = 3;  // >= 1; band k of N shows (k + 1) / N

  // Gooch: k_cool = blue + alpha · base, k_warm = yellow + beta · base.
  Vec3 goochBlue{0, 0, 0.55};
  Vec3 goochYellow{0.3, 0.3, 0};
  double goochAlpha = 0.25, goochBeta = 0.5;

  // Hemisphere: up = the camera's image-plane up when zero (sky is always
  // above in the picture, as the headlight always comes from the viewer).
  Vec3 hemisphereUp{0, 0, 0};
  Vec3 skyColor{0.95, 0.95, 1.0};
  Vec3 groundColor{0.3, 0.27, 0.25};

  // Faces seen from behind (open meshes, scans) are lit with the normal
  // flipped toward the viewer instead of showing up black.
  bool twoSided = true;
  // Supersampling: samplesPerAxis² samples on a regular grid in every pixel
  // (2 → 4×); 1 gives aliased, exactly quantised pixels. 1..4.
  int samplesPerAxis = 2;
  Background background = Background::Transparent;
};

// The image and what the rasteriser knew per pixel.
struct ShadedRender {
  RasterImage image;
  // View depth (Projector::depth) of the nearest surface sample in the pixel;
  // +infinity where no sample is covered. Row-major from the top-left.
  std::vector<float> depth;
  // Covered samples out of samplesPerAxis², scaled to 0..255 (the alpha of a
  // transparent-background image).
  std::vector<std::uint8_t> coverage;
};

// Throws ParameterError on a size outside 1..16384, bad parameters or a
// camera that does not define a view.
ShadedRender renderShadedBuffers(const Geometry& geometry, const Camera& camera, int width, int height,
                                 const ShadingParameters& parameters);
RasterImage renderShaded(const Geometry& geometry, const Camera& camera, int width, int height,
                         const ShadingParameters& parameters);

// The colour (before display clamping) one surface point gets: unit normal n,
// unit direction toward the light l, image-plane up vector `up`. Exposed so
// that tests and previews evaluate exactly the rasteriser's formula.
Vec3 shadeColor(const ShadingParameters& parameters, Vec3 n, Vec3 l, Vec3 up);

}  // namespace photic
