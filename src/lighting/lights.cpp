#include "photic/core/error.h"
#include "photic/lighting/lights.h"

namespace photic {

std::string toString(AuxiliaryLight::Type type) {
  switch (type) {
    case AuxiliaryLight::Type::Spot: return "spot";
    case AuxiliaryLight::Type::Point: return "point";
    case AuxiliaryLight::Type::Directional: return "directional";
  }
  return "unknown";
}

AuxiliaryLight::Type auxiliaryLightTypeFromString(const std::string& s) {
  if (s == "spot") return AuxiliaryLight::Type::Spot;
  if (s == "point") return AuxiliaryLight::Type::Point;
  if (s == "directional") return AuxiliaryLight::Type::Directional;
  throw ParameterError("unknown light type '" + s + "' (expected spot, point or directional)");
}

}  // namespace photic
