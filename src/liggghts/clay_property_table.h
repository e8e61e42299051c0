// Reads model clay's parameters from 'fix property/global' (LIGGGHTS'
// convention), checks each against the table in clay_parameters.h and keeps
// the radius-independent coefficients of every type pair. Translation only:
// the law itself lives in src/law/.
#ifndef CLAY_PROPERTY_TABLE_H
#define CLAY_PROPERTY_TABLE_H

#include "clay_law.h"
#include "clay_parameters.h"

#include "comm.h"
#include "error.h"
#include "fix_property_global.h"
#include "lammps.h"
#include "modify.h"

#include <cstring>
#include <set>
#include <string>
#include <vector>

namespace clay {

// The name a 'fix property/global' registers (its variablename) is private in LIGGGHTS 3.8 and
// has no getter, and the check for misspelt parameters needs every fix's name. An explicit
// instantiation may name a private member (C++ [temp.explicit]); this one hands out a
// pointer to that member and nothing else. Read only.
namespace detail {
struct PropertyName {
  typedef char *LAMMPS_NS::FixPropertyGlobal::*type;
  friend type member(PropertyName);
};
template <typename Tag, typename Tag::type M> struct Expose {
  friend typename Tag::type member(Tag) { return M; }
};
template struct Expose<PropertyName, &LAMMPS_NS::FixPropertyGlobal::variablename>;
inline const char *propertyName(LAMMPS_NS::FixPropertyGlobal *fix) {
  return fix->*member(PropertyName());
}
} // namespace detail

class PropertyTable {
public:
  // Reads every parameter; stops the run with a LIGGGHTS error on bad input.
  // For a wall model (wallTypeLo > 0) the pairs with a wall type in
  // [wallTypeLo, wallTypeHi] are checked as sphere-on-wall contacts.
  void read(LAMMPS_NS::LAMMPS *lmp, int ntypes, const char *caller, int wallTypeLo = 0,
            int wallTypeHi = 0) {
    ntypes_ = ntypes;
    defaultsUsed_.clear();
    // a misspelt parameter would run with the default of the one it means: an error
    for (int f = 0; f < lmp->modify->nfix; ++f)
      if (std::strcmp(lmp->modify->fix[f]->style, "property/global") == 0) {
        const char *name =
            detail::propertyName(static_cast<LAMMPS_NS::FixPropertyGlobal *>(lmp->modify->fix[f]));
        const std::string msg = name ? unknownParameterMessage(name) : "";
        if (!msg.empty())
          lmp->error->all(FLERR, msg.c_str());
      }
    std::vector<std::vector<ClayParameters>> params(ntypes + 1,
                                                    std::vector<ClayParameters>(ntypes + 1));
    for (const ParameterSpec &spec : kParameterSpecs) {
      for (int i = 1; i <= ntypes; ++i)
        for (int j = 1; j <= ntypes; ++j) {
          ClayParameters &p = params[i][j];
          if (spec.layout == Layout::PerType) {
            p.*spec.fieldA = value(lmp, spec, i, 0, caller);
            p.*spec.fieldB = value(lmp, spec, j, 0, caller);
          } else {
            p.*spec.fieldA = value(lmp, spec, i, j, caller);
          }
        }
    }
    coefficients_.assign((ntypes + 1) * (ntypes + 1), PairCoefficients());
    for (int i = 1; i <= ntypes; ++i)
      for (int j = 1; j <= ntypes; ++j) {
        const bool wall = wallTypeLo > 0 && j >= wallTypeLo && j <= wallTypeHi;
        const std::string msg = checkPair(params[i][j], where(i, j), wall);
        if (!msg.empty())
          lmp->error->all(FLERR, msg.c_str());
        coefficients_[i * (ntypes + 1) + j] = pairCoefficients(params[i][j]);
      }
    if (!defaultsUsed_.empty() && lmp->comm->me == 0) {
      // Defaults are never silent: say which ones are in effect. Every `run`
      // and every wall model reads the table again; the same message once per
      // process is enough (a deck that changes the set gets the new one).
      const std::string msg = std::string(caller) +
                              ": parameters not set, defaults used: " + defaultsUsed_ +
                              " (docs/reference/model_clay.md)";
      static std::set<std::string> said;
      if (said.insert(msg).second)
        lmp->error->message(FLERR, msg.c_str());
    }
  }

  const PairCoefficients &pair(int i, int j) const { return coefficients_[i * (ntypes_ + 1) + j]; }
  const std::vector<PairCoefficients> &all() const { return coefficients_; }
  int ntypes() const { return ntypes_; }

private:
  static std::string where(int i, int j) {
    if (j == 0)
      return "type " + std::to_string(i);
    return "types " + std::to_string(i) + "-" + std::to_string(j);
  }

  // One value of one parameter (fallback when the fix is absent and optional).
  double value(LAMMPS_NS::LAMMPS *lmp, const ParameterSpec &spec, int i, int j,
               const char *caller) {
    const int n = ntypes_;
    const char *svm = spec.layout == Layout::PerType       ? "peratomtype"
                      : spec.layout == Layout::PerTypePair ? "peratomtypepair"
                                                           : "scalar";
    const int len1 = spec.layout == Layout::Scalar ? 0 : n;
    const int len2 = spec.layout == Layout::PerTypePair ? n : 0;
    auto *fix = static_cast<LAMMPS_NS::FixPropertyGlobal *>(lmp->modify->find_fix_property(
        spec.name, "property/global", svm, len1, len2, caller, false));
    if (!fix) {
      if (spec.required)
        lmp->error->all(FLERR, missingMessage(spec).c_str());
      if (i == 1 && (j <= 1))
        defaultsUsed_ += (defaultsUsed_.empty() ? "" : ", ") + std::string(spec.name) + " = " +
                         fallbackString(spec);
      return spec.fallback;
    }
    double v = 0.0;
    std::string at;
    if (spec.layout == Layout::Scalar) {
      v = fix->compute_scalar();
      at = "all types";
    } else if (spec.layout == Layout::PerType) {
      v = fix->compute_vector(i - 1);
      at = where(i, 0);
    } else {
      v = fix->compute_array(i - 1, j - 1);
      at = where(i, j);
    }
    const std::string msg = checkValue(spec, v, at);
    if (!msg.empty())
      lmp->error->all(FLERR, msg.c_str());
    return v;
  }

  int ntypes_ = 0;
  std::string defaultsUsed_;
  std::vector<PairCoefficients> coefficients_;
};

} // namespace clay

#endif
