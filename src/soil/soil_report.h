// Output of clay-soil: a readable table, one JSON object, and a LIGGGHTS deck
// fragment of 'fix property/global' lines. No LIGGGHTS include.
#ifndef SOIL_REPORT_H
#define SOIL_REPORT_H

#include "soil_mapping.h"

#include <string>
#include <vector>

namespace soil {

// One soil state, or a two-layer profile: 'upper' over a pan starting
// 'panTop' metres below the surface.
struct SoilProfile {
  std::string name;
  ModelParameters upper;
  bool layered = false;
  ModelParameters pan;
  double panTop = 0.0;               // m
  std::vector<std::string> userRows; // Table 2 rows replaced from a coefficient file
  Table2 table;
};

std::string tableReport(const SoilProfile &p);
std::string jsonReport(const SoilProfile &p);
// The ID prefix of the fragment's property fixes (fix clay_<property>): a deck or a
// calibration replaces one with 'unfix clay_<property>'. The fragment states it as
// clayFixPrefix, which is where postprocess/ reads it.
inline constexpr const char *kFragmentFixPrefix = "clay_";
// Atom types: 1 upper soil, 2 lower soil (= upper for one state), 3 tool.
std::string liggghtsFragment(const SoilProfile &p, const std::string &commandLine);

} // namespace soil

#endif
