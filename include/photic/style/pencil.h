// Graphite pencil on paper, after Sousa & Buchanan as simplified in the
// dissertation's 6.3.3 (SPEC §5.6): a grade 9H … 8B, a pressure profile across
// the stroke, and graphite deposited per paper cell by pressure × grade ×
// paper height, the peaks of the paper's tooth catching graphite first.
#pragma once
#include <string>

namespace photic {

// The nineteen grades from the hardest to the softest; an H grade's name
// puts the number after the letter (H9 is "9H", B2 is "2B").
enum class PencilGrade { H9, H8, H7, H6, H5, H4, H3, H2, H, F, HB, B, B2, B3, B4, B5, B6, B7, B8 };

inline constexpr int kPencilGradeCount = 19;

// "9H" … "2H", "H", "F", "HB", "B", "2B" … "8B". The parser throws
// ParameterError listing the accepted names.
std::string toString(PencilGrade grade);
PencilGrade pencilGradeFromString(const std::string& name);

// What a grade means to the deposit (all in [0, 1], each non-decreasing from
// 9H to 8B, so a softer grade never deposits less):
//   softness = index / 18 (9H: 0, HB: 10/18, 8B: 1), hardness = 1 − softness;
//   darkness = 0.08 + 0.9 softness²: the graphite a fully pressed cell holds
//     (9H 0.08, 2H 0.22, HB 0.36, 2B 0.48, 6B 0.79, 8B 0.98);
//   reach = 0.45 + 0.45 softness: how deep below the paper's top (height 1)
//     the tip reaches at full pressure (soft leads crumble into the tooth);
//   tipWidth = 0.6 + 0.4 softness: the part of the stroke's width the lead
//     touches (6.3.3's tip shape: a hard lead holds a fine point, a soft one
//     wears broad), so with the same stroke a 2H line is thinner than a 6B.
struct PencilGradeInfo {
  double softness = 0, hardness = 0, darkness = 0, reach = 0, tipWidth = 0;
};
PencilGradeInfo pencilGradeInfo(PencilGrade grade);

// The pressure at a point of the tip (6.3.3: 1 in the middle, 0.2 at the
// boundary), linear in the distance from the centre line:
//   p = strokePressure · (1 − 0.8 ρ),
// ρ in [0, 1] the fraction of the way from the centre to the tip's boundary;
// ρ and strokePressure are clamped to [0, 1].
double pencilPressure(double strokePressure, double rho);

// Graphite a paper cell of height h (in [0, 1], 1 the top of the tooth)
// receives from a tip pressing with pressure p (in [0, 1]):
//   level   = 1 − reach · √p                      (how far down the tip reaches)
//   contact = clamp((h − level) / 0.15, 0, 1)     (cells above the level touch)
//   deposit = darkness · (0.5 + 0.5 p) · contact
// in [0, darkness]. It never decreases with p, with the grade's softness, or
// with h (higher cells catch graphite first: at a light pressure only the
// peaks take any). The cell's reflectance is then reduced by the deposit: the
// mark is the pencil colour at alpha = deposit over the paper. Inputs are
// clamped to [0, 1]; NaN counts as 0.
double graphiteDeposit(double height, double pressure, PencilGrade grade);

// The pencil's mark at a point of a stroke: ρ in [0, 1] the fraction of the
// way from the stroke's centre line to its boundary (|u| on the strip, the
// radial fraction in the round caps), the tip covering ρ < tipWidth:
//   graphiteDeposit(h, pencilPressure(strokePressure, ρ / tipWidth), grade)
// there, 0 beyond. Never less for more pressure, a softer grade, a higher
// cell, or a point nearer the centre line.
double pencilMark(double height, double strokePressure, double rho, PencilGrade grade);

}  // namespace photic
