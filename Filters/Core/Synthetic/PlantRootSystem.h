// Synthetic plants at their real size, for judging root identity on
// architectures unlike the thesis' protocol crowns (SyntheticRootSystem.h):
// the features that make a hierarchy hard.
//
// World units are centimetres, z points up, the roots grow towards -z; the
// seed (the stem's lower end, or the top of a taproot) is at z = 0.
//
// Maize: a stem of 2.5-4 mm radius and 2-3.5 cm (the crown above the seed);
// a primary root from the stem's end and 2-4 seminal roots beside it;
// 2-4 whorls of nodal roots 4-6 times thinner than the stem, the top whorl's
// only 1.5-10 mm long; first-order laterals (0.15-0.25 mm radius) on all of
// them, some of which reach well beyond their parent's tip, and second-order
// laterals (0.12-0.18 mm) on those longer than 2 cm. Levels follow the method's meaning: every
// root from the stem (primary, seminal, nodal) is level 1.
//
// Taproot (a dicot): a primary root of 1.2-2.2 mm radius at the top,
// tapering, 8-14 cm; laterals a quarter to two fifths of its local radius,
// the upper ones long, a quarter of them bending down to end deeper than the
// primary's tip; second-order laterals. The primary root is level 1.
//
// Several plants per species: every size, count and angle above is drawn
// per seed. An excavated crown cuts every root at a plane below the seed.
#pragma once

#include "SyntheticRootSystem.h"

#include <cstdint>

namespace toporoot
{

enum class PlantSpecies
{
  Maize,
  Taproot,
};

struct PlantRootParameters
{
  PlantSpecies species = PlantSpecies::Maize;
  uint64_t seed = 1;
  /// An excavated crown: roots are cut this far below the seed (cm), so
  /// they end at a plane; 0 keeps the whole plant.
  double excavationDepth = 0;
  /// Highest level generated: 1 (the roots from the stem, or the primary
  /// root), 2 with first-order laterals, 3 with second-order ones.
  int maxLevel = 3;
  /// Sample spacing of the centrelines (cm).
  double step = 0.03;
};

/// Deterministic for a given seed. Throws std::invalid_argument with one
/// sentence for parameters out of range.
SyntheticRootSystem makePlantRootSystem(const PlantRootParameters& p);

} // namespace toporoot
