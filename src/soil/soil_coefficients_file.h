// A user's own Table 2 coefficients, for a soil other than the paper's.
// File format (docs/soil-properties.md): one row per line,
//   <key> <a> <b> [<c> [<d>]]      e.g.  youngs_modulus 82.1 89.8 0.15 10.3
// keys: youngs_modulus shear_strength cohesion adhesion soil_friction metal_friction;
// '#' starts a comment; rows not given keep the published coefficients; the
// equations' forms and units stay those of Table 2.
#ifndef SOIL_COEFFICIENTS_FILE_H
#define SOIL_COEFFICIENTS_FILE_H

#include "soil_regressions.h"

#include <string>
#include <vector>

namespace soil {

// Applies the file to 'table'; returns the keys it set. Throws
// std::runtime_error naming the file and line on any problem.
std::vector<std::string> applyCoefficientsFile(const std::string &path, Table2 &table);
// Same, from text already read ('source' names it in messages).
std::vector<std::string> applyCoefficientsText(const std::string &text, const std::string &source,
                                               Table2 &table);

} // namespace soil

#endif
