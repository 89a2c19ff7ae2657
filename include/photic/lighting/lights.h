// The PEL light model (SPEC 1.2): a main light that follows the camera and
// auxiliary lights each bound to a region of the surface. Lights are stored in
// the mesh's working (normalised) space.
#pragma once
#include <string>
#include <vector>

#include "photic/core/vec.h"

namespace photic {

enum class MainLight {
  Headlight,  // directional along the viewing axis: l = -forward
  EyePoint,   // point light at the eye: l = v_p
};

struct AuxiliaryLight {
  enum class Type { Spot, Point, Directional };
  Type type = Type::Spot;
  Vec3 position{0, 0, 0};   // spot and point lights
  // Spot: the axis (unit, pointing away from the light); a zero vector means
  // "toward the region's area-weighted centroid". Directional: the direction
  // the light travels (l = -direction).
  Vec3 direction{0, 0, 0};
  double intensity = 1.0;   // k_aux I_aux
  // Attenuation 1 / (kc + kl δ + kq δ²), δ = |x - p| (spot and point).
  double kc = 1.0, kl = 0.0, kq = 0.0;
  // Spot cut-off half-angle in degrees; <= 0 means "just wide enough to cover
  // the whole region" (plus a margin), so no cut-off edge falls inside it.
  double cutoffDegrees = 0;
  // The region S̄ this light shades: vertex indices of the mesh.
  std::vector<int> region;

  bool operator==(const AuxiliaryLight&) const = default;
};

struct LightRig {
  MainLight main = MainLight::Headlight;
  double mainIntensity = 1.0;
  std::vector<AuxiliaryLight> auxiliary;

  bool operator==(const LightRig&) const = default;
};

std::string toString(AuxiliaryLight::Type type);
// Parses "spot", "point" or "directional"; throws ParameterError otherwise.
AuxiliaryLight::Type auxiliaryLightTypeFromString(const std::string& s);

}  // namespace photic
