// Parsers of photic-render's flag values. Each throws UsageError (exit
// code 2) with a one-line message naming the flag and the value.
#pragma once
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "../common/cli_text.h"
#include "photic/core/vec.h"
#include "photic/scene/Scene.h"
#include "photic/scene/light_design.h"

namespace photic::cli {

std::vector<std::string> split(const std::string& s, char sep);
double number(const std::string& text, const std::string& flag);
std::vector<double> numbers(const std::string& text, const std::string& flag, std::size_t minCount,
                            std::size_t maxCount, const char* form);
Vec3 vec3(const std::string& text, const std::string& flag);
// --dpi: a finite number > 0 (pixels per inch of a PDF page).
double pdfDpi(const std::string& text);
// WIDTHxHEIGHT, 1..32768 each.
std::pair<int, int> imageSize(const std::string& text);
// 'spot pos=0.5,1,2 region=0.1,0.2,0,0.3 intensity=1.2 atten=1,0,0 cutoff=40'
SceneLight parseLight(const std::string& spec);
// --optimize-light 'spot add-detail region=CX,CY,CZ,R [intensity=K] [atten=KC,KL,KQ]'
struct OptimizeLightSpec {
  AuxiliaryLight::Type type = AuxiliaryLight::Type::Spot;
  LightGoal goal = LightGoal::AddDetail;
  LightRegion region;
  double intensity = 1, kc = 1, kl = 0, kq = 0;
};
OptimizeLightSpec parseOptimizeLight(const std::string& spec);

// TYPE=VALUE as --trim and --threshold take it; TYPE a scene line-type name.
std::pair<LineType, std::string> typedValue(const std::string& text, const std::string& flag);

// Checked values of flags: each throws UsageError naming the flag.
template <class T>
T checked(const std::string& flag, T value, bool ok, const char* expected) {
  if (!ok) throw UsageError(flag + ": expected " + expected);
  return value;
}
double positive(const std::string& text, const char* flag);
double nonNegative(const std::string& text, const char* flag);
// A number in [least, most].
double within(const std::string& text, const char* flag, double least, double most);
int wholeNumber(const std::string& text, const char* flag, int least, int most);
// A name through a parser that throws ParameterError listing the names.
template <class Parse>
auto named(const std::string& text, const char* flag, Parse parse) {
  try {
    return parse(text);
  } catch (const std::exception& e) {
    throw UsageError(std::string(flag) + ": " + e.what());
  }
}

}  // namespace photic::cli
