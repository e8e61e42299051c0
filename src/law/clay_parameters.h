// The parameter table of model clay: names, units, ranges and defaults, and
// the checks that turn bad input into a message naming the parameter, its
// unit and its valid range. No LIGGGHTS include; the adapter raises the
// messages as LIGGGHTS errors. docs/reference/model_clay.md lists the same table (a test compares them).
#ifndef CLAY_PARAMETERS_H
#define CLAY_PARAMETERS_H

#include "clay_law.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace clay {

enum class Layout { PerType, PerTypePair, Scalar };

struct ParameterSpec {
  const char *name;   // fix property/global name (camelCase, LIGGGHTS style)
  const char *symbol; // symbol and equation of the paper
  const char *unit;   // SI unit, "-" if dimensionless
  Layout layout;
  bool required; // false: 'fallback' is used when the fix is absent
  double fallback;
  double lo, hi;       // valid range
  bool loOpen, hiOpen; // true: the bound itself is excluded
  // where the value goes; per type: fieldA for type a, fieldB for type b of the pair
  double ClayParameters::*fieldA;
  double ClayParameters::*fieldB;
  // the default in words where it is no value of the valid range: an option that is
  // off unless given (its fallback then stands for "off" and is never checked)
  const char *fallbackText = nullptr;
};

// clang-format off
inline const ParameterSpec kParameterSpecs[] = {
  {"youngsModulus",             "E (eq. 2)",             "Pa", Layout::PerType,     true,  0.0, 0.0, HUGE_VAL, true,  true, &ClayParameters::youngsA, &ClayParameters::youngsB},
  {"poissonsRatio",             "nu (eqs. 2, 4)",        "-",  Layout::PerType,     true,  0.0, 0.0, 0.5,      false, true, &ClayParameters::poissonA, &ClayParameters::poissonB},
  {"coefficientFriction",       "mu = tan(phi_mu) (Coulomb, eq. 6)", "-", Layout::PerTypePair, true, 0.0, 0.0, HUGE_VAL, false, true, &ClayParameters::friction, nullptr},
  {"clayDampingRatio",          "beta (eq. 5)",          "-",  Layout::PerTypePair, true,  0.0, 0.0, 1.0,      false, true, &ClayParameters::dampingRatio, nullptr},
  {"clayCohesion",              "c (eq. 6)",             "Pa", Layout::PerTypePair, true,  0.0, 0.0, HUGE_VAL, false, true, &ClayParameters::cohesion, nullptr},
  {"clayElasticLimit",          "eps_e = delta/D_eq",    "-",  Layout::PerTypePair, true,  0.0, 0.0, 1.0,      true,  false, &ClayParameters::elasticLimit, nullptr},
  // k3 has no default a soil would have (k3 = 1 is some 500 times less cohesion than any
  // state's): a deck that leaves it out, or misspells it, is an error, not a weak soil
  {"clayCohesionK3",            "k3 (eq. 6)",            "-",  Layout::PerTypePair, true,  0.0, 0.0, HUGE_VAL, true,  true, &ClayParameters::cohesionK3, nullptr},
  {"clayCohesionK4",            "k4 (eq. 6)",            "-",  Layout::PerTypePair, false, 1.0, 0.0, HUGE_VAL, false, true, &ClayParameters::cohesionK4, nullptr},
  {"clayPlasticStiffnessRatio", "k_p/k_n",               "-",  Layout::PerTypePair, false, 0.5, 0.0, 1.0,      true,  false, &ClayParameters::plasticStiffnessRatio, nullptr},
  {"clayBreakageLimit",         "eps_b = delta/D_eq",    "-",  Layout::PerTypePair, false, 0.0, 0.0, 1.0,      false, true, &ClayParameters::breakageLimit, nullptr},
  {"clayBrittleBond",           "brittle-bond switch, 0 or 1", "-", Layout::PerTypePair, false, 0.0, 0.0, 1.0, false, false, &ClayParameters::brittleBond, nullptr},
  {"clayFrictionOnNetForce",    "friction on max(0, F_rep - F_coh), 0 or 1", "-", Layout::PerTypePair, false, 0.0, 0.0, 1.0, false, false, &ClayParameters::frictionOnNetForce, nullptr},
  {"clayBondShearRatio",        "r_s: bond shear strength r_s F_coh", "-", Layout::PerTypePair, false, 0.0, 0.0, HUGE_VAL, true, true, &ClayParameters::bondShearRatio, nullptr, "off"},
  {"clayCohesionStrainLimit",   "eps_c = delta_c/D_eq (eq. 6 cap)", "-", Layout::PerTypePair, false, 1.0, 0.0, 1.0, true, false, &ClayParameters::cohesionStrainLimit, nullptr},
  {"clayBondTensileStrength",   "sigma_t: a bond's F_coh >= sigma_t A_int (tensile strength of its own)", "Pa", Layout::PerTypePair, false, 0.0, 0.0, HUGE_VAL, false, true, &ClayParameters::bondTensileStrength, nullptr},
  {"clayBondGrowth",            "bond growth switch, 0 or 1 (0: bonds as the preparation left them)", "-", Layout::PerTypePair, false, 1.0, 0.0, 1.0, false, false, &ClayParameters::bondGrowth, nullptr},
  {"clayBondBendingRatio",      "r_b: bond bending strength r_b F_rep a/4 (rolling_friction clay)", "-", Layout::PerTypePair, false, 0.0, 0.0, HUGE_VAL, false, true, &ClayParameters::bondBendingRatio, nullptr, "off"},
  {"clayBondRadiusRatio",       "lambda_b: bond radius a = lambda_b R_min (rolling_friction clay)", "-", Layout::PerTypePair, false, 1.0, 0.0, 1.0, true, false, &ClayParameters::bondRadiusRatio, nullptr},
  {"clayStiffnessAlpha",        "alpha_k (eqs. 2, 4)",   "-",  Layout::Scalar,      false, 1.0, 0.0, HUGE_VAL, false, true, &ClayParameters::alphaK, nullptr},
  {"clayStiffnessBeta",         "beta_k (eq. 2)",        "-",  Layout::Scalar,      false, 1.0, 0.0, HUGE_VAL, true,  true, &ClayParameters::betaK, nullptr},
  {"clayStiffnessGamma",        "gamma_k (eq. 2)",       "-",  Layout::Scalar,      false, 1.0, 0.0, HUGE_VAL, false, true, &ClayParameters::gammaK, nullptr},
};
// clang-format on

inline const ParameterSpec *findSpec(const std::string &name) {
  for (const ParameterSpec &s : kParameterSpecs)
    if (name == s.name)
      return &s;
  return nullptr;
}

inline std::string formatNumber(double v) {
  if (std::isinf(v))
    return v > 0 ? "inf" : "-inf";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// The default as the docs and the run's message give it: its value, or its words.
inline std::string fallbackString(const ParameterSpec &s);

// "[0, 0.5)" style text of the valid range.
inline std::string rangeText(const ParameterSpec &s) {
  return std::string(s.loOpen ? "(" : "[") + formatNumber(s.lo) + ", " + formatNumber(s.hi) +
         (s.hiOpen || std::isinf(s.hi) ? ")" : "]");
}

inline std::string fallbackString(const ParameterSpec &s) {
  return s.fallbackText ? s.fallbackText : formatNumber(s.fallback);
}

inline bool inRange(const ParameterSpec &s, double v) {
  if (!std::isfinite(v))
    return false;
  if (s.loOpen ? !(v > s.lo) : !(v >= s.lo))
    return false;
  if (s.hiOpen ? !(v < s.hi) : !(v <= s.hi))
    return false;
  return true;
}

// Empty when fine, else the message to stop the run with. 'where' names the
// type or type pair ("type 2", "types 1-2").
inline std::string checkValue(const ParameterSpec &s, double v, const std::string &where) {
  if (inRange(s, v))
    return "";
  return std::string("model clay: ") + s.name + " (" + s.symbol + ", unit " + s.unit +
         ") = " + formatNumber(v) + " for " + where + " is outside its valid range " + rangeText(s);
}

inline std::string missingMessage(const ParameterSpec &s) {
  const char *layout = s.layout == Layout::PerType       ? "peratomtype"
                       : s.layout == Layout::PerTypePair ? "peratomtypepair"
                                                         : "scalar";
  return std::string("model clay: required parameter ") + s.name + " (" + s.symbol + ", unit " +
         s.unit + ", valid range " + rangeText(s) + ") is missing: define it with 'fix ID all " +
         "property/global " + s.name + " " + layout + " ...'";
}

// Edit distance of two names, ignoring case (the misspellings a user makes: a letter's case,
// one letter more, less or another).
inline std::size_t nameDistance(const std::string &a, const std::string &b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j)
    row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                        std::tolower(static_cast<unsigned char>(b[j - 1]));
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (same ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

// A 'fix property/global' whose name starts with "clay" is meant for model clay: one that is
// not a parameter of the model would silently leave the parameter it misspells at its
// default (clayCohesionk3 for clayCohesionK3: k3 = 1, some 500 times less cohesion). Empty
// when the name is a parameter or not meant for the model; else the message naming the
// closest parameter.
inline std::string unknownParameterMessage(const std::string &name) {
  if (name.rfind("clay", 0) != 0 || findSpec(name))
    return "";
  const ParameterSpec *best = nullptr;
  std::size_t bestDistance = 0;
  for (const ParameterSpec &s : kParameterSpecs) {
    const std::size_t d = nameDistance(name, s.name);
    if (!best || d < bestDistance) {
      best = &s;
      bestDistance = d;
    }
  }
  return std::string("model clay: fix property/global ") + name +
         " is not a parameter of model clay (a name that starts with 'clay' is read as one); "
         "did you mean " + best->name + " (" + best->symbol + ", unit " + best->unit +
         ", valid range " + rangeText(*best) + ")? The parameters: docs/reference/model_clay.md";
}

// Checks that involve more than one parameter of a pair; empty when fine.
// wall: the pair is a sphere (type a) on a wall (type b), whose normal spring
// is half as stiff for the same moduli (wallSeriesYoungs), so the cohesion
// check is stricter there.
inline std::string checkPair(const ClayParameters &p, const std::string &where, bool wall = false) {
  const double nu = 0.5 * (p.poissonA + p.poissonB);
  if (!(p.alphaK * nu < 1.0))
    return "model clay: clayStiffnessAlpha * poissonsRatio must be < 1 (eq. 4 gives a shear "
           "spring ks = kn (1 - alpha_k nu)/(1 + nu) <= 0 otherwise); alpha_k = " +
           formatNumber(p.alphaK) + ", nu = " + formatNumber(nu) + " for " + where;
  if (p.brittleBond != 0.0 && p.brittleBond != 1.0)
    return "model clay: clayBrittleBond (brittle bond switch, unit -) = " +
           formatNumber(p.brittleBond) + " for " + where +
           " must be 0 (the bond survives sliding, the paper's law) or 1 (sliding breaks it)";
  if (p.frictionOnNetForce != 0.0 && p.frictionOnNetForce != 1.0)
    return "model clay: clayFrictionOnNetForce (friction switch, unit -) = " +
           formatNumber(p.frictionOnNetForce) + " for " + where +
           " must be 0 (friction on the repulsion F_rep, the paper's law) or 1 (on the net "
           "compression max(0, F_rep - F_coh))";
  if (p.bondGrowth != 0.0 && p.bondGrowth != 1.0)
    return "model clay: clayBondGrowth (bond growth switch, unit -) = " + formatNumber(p.bondGrowth) +
           " for " + where +
           " must be 1 (bonds grow with the largest overlap and form on contact, the paper's law) or 0 "
           "(bonds keep the strength the preparation gave them, none form)";
  if (p.brittleBond != 0.0 && p.bondShearRatio > 0.0)
    return "model clay: clayBondShearRatio = " + formatNumber(p.bondShearRatio) +
           " with clayBrittleBond 1 for " + where +
           " is not defined: a brittle bond is the bond shear ratio 1 (it breaks when its "
           "shear force exceeds mu F_rep + F_coh); set one of them, not both";
  if (!(p.breakageLimit < p.elasticLimit))
    return "model clay: clayBreakageLimit (eps_b, unit -) = " + formatNumber(p.breakageLimit) +
           " for " + where +
           " must be smaller than clayElasticLimit = " + formatNumber(p.elasticLimit) +
           " (valid range [0, clayElasticLimit))";
  if (p.cohesion > 0.0) {
    // kc/kp of every sphere pair (whatever the radii) or of a sphere on a
    // wall: attraction must grow more slowly than plastic repulsion or
    // contacts loaded past their elastic limit collapse (cohesionToPlasticStiffness)
    const double ratio = cohesionToPlasticStiffness(pairCoefficients(p), wall);
    if (!(ratio < 1.0))
      return "model clay: cohesion too strong for " + where + (wall ? " (sphere on wall)" : "") +
             ": the cohesive stiffness of eq. 6 reaches " + formatNumber(ratio) +
             " times the plastic stiffness (must be < 1); lower clayCohesion (Pa) or "
             "coefficientFriction^clayCohesionK4/clayCohesionK3, or raise youngsModulus or "
             "clayPlasticStiffnessRatio";
  }
  return "";
}

} // namespace clay

#endif
