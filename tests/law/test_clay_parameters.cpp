// Tier 1: the parameter table's checks and messages.
#include "clay_parameters.h"

#include <gtest/gtest.h>

using namespace clay;

TEST(Parameters, RangesNameParameterUnitAndRange) {
  const ParameterSpec *nu = findSpec("poissonsRatio");
  ASSERT_NE(nu, nullptr);
  EXPECT_EQ(checkValue(*nu, 0.3, "type 1"), "");
  EXPECT_EQ(checkValue(*nu, 0.0, "type 1"), "");
  const std::string m = checkValue(*nu, 0.5, "type 2");
  EXPECT_NE(m.find("poissonsRatio"), std::string::npos);
  EXPECT_NE(m.find("[0, 0.5)"), std::string::npos);
  EXPECT_NE(m.find("type 2"), std::string::npos);
  EXPECT_NE(checkValue(*findSpec("clayDampingRatio"), 1.0, "types 1-1"), "");
  EXPECT_EQ(checkValue(*findSpec("clayDampingRatio"), 0.0, "types 1-1"), "");
  EXPECT_NE(checkValue(*findSpec("youngsModulus"), -1.0, "type 1").find("unit Pa"),
            std::string::npos);
  EXPECT_NE(checkValue(*findSpec("youngsModulus"), 0.0, "type 1"), "");
  EXPECT_NE(checkValue(*findSpec("clayCohesion"), -1.0, "types 1-2"), "");
  EXPECT_EQ(checkValue(*findSpec("clayCohesion"), 0.0, "types 1-2"), "");
  EXPECT_NE(checkValue(*findSpec("clayElasticLimit"), 0.0, "types 1-2"), "");
  EXPECT_NE(checkValue(*findSpec("clayCohesion"), NAN, "types 1-2"), "");
}

TEST(Parameters, RequiredSixAndDefaults) {
  int required = 0;
  for (const ParameterSpec &s : kParameterSpecs)
    required += s.required;
  EXPECT_EQ(required, 7);
  for (const char *n : {"youngsModulus", "poissonsRatio", "coefficientFriction", "clayDampingRatio",
                        "clayCohesion", "clayElasticLimit", "clayCohesionK3"})
    EXPECT_TRUE(findSpec(n)->required) << n;
  for (const ParameterSpec &s : kParameterSpecs)
    if (!s.required && !s.fallbackText) {
      EXPECT_TRUE(inRange(s, s.fallback)) << s.name << " default outside its own range";
    }
  EXPECT_NE(missingMessage(*findSpec("clayCohesion")).find("peratomtypepair"), std::string::npos);
}

TEST(Parameters, MisspeltNamesAreErrorsNamingTheClosest) {
  EXPECT_EQ(unknownParameterMessage("clayCohesionK3"), "");  // a parameter
  EXPECT_EQ(unknownParameterMessage("youngsModulus"), "");   // another's name space
  EXPECT_EQ(unknownParameterMessage("coefficientRollingFriction"), "");
  const std::string m = unknownParameterMessage("clayCohesionk3");
  EXPECT_NE(m.find("clayCohesionk3 is not a parameter"), std::string::npos);
  EXPECT_NE(m.find("did you mean clayCohesionK3"), std::string::npos);
  EXPECT_NE(unknownParameterMessage("clayElasticLimt").find("did you mean clayElasticLimit"),
            std::string::npos);
  EXPECT_NE(unknownParameterMessage("clayBondShear").find("did you mean clayBondShearRatio"),
            std::string::npos);
  EXPECT_EQ(nameDistance("abc", "ABD"), 1u);
}

TEST(Parameters, PairChecks) {
  ClayParameters p;
  p.youngsA = p.youngsB = 50e6;
  p.poissonA = p.poissonB = 0.3;
  p.friction = 0.5;
  p.elasticLimit = 0.01;
  EXPECT_EQ(checkPair(p, "types 1-1"), "");
  p.alphaK = 4.0; // 4 * 0.3 >= 1: ks <= 0
  EXPECT_NE(checkPair(p, "types 1-1").find("clayStiffnessAlpha"), std::string::npos);
  p.alphaK = 1.0;
  p.breakageLimit = 0.02;
  EXPECT_NE(checkPair(p, "types 1-1").find("clayBreakageLimit"), std::string::npos);
  p.breakageLimit = 0.0;
  p.brittleBond = 0.5; // a switch, not a fraction
  const std::string brittle = checkPair(p, "types 1-2");
  EXPECT_NE(brittle.find("clayBrittleBond"), std::string::npos);
  EXPECT_NE(brittle.find("types 1-2"), std::string::npos);
  p.brittleBond = 1.0;
  EXPECT_EQ(checkPair(p, "types 1-1"), "");
  // a bond shear strength of its own is not defined beside the brittle bond (which is
  // the bond shear ratio 1): the message names both and the pair
  p.bondShearRatio = 0.5;
  const std::string both = checkPair(p, "types 1-2");
  EXPECT_NE(both.find("clayBondShearRatio"), std::string::npos);
  EXPECT_NE(both.find("clayBrittleBond"), std::string::npos);
  EXPECT_NE(both.find("types 1-2"), std::string::npos);
  p.brittleBond = 0.0;
  EXPECT_EQ(checkPair(p, "types 1-1"), "");
  p.bondShearRatio = 0.0;
  p.frictionOnNetForce = 0.5; // a switch
  EXPECT_NE(checkPair(p, "types 1-1").find("clayFrictionOnNetForce"), std::string::npos);
  p.frictionOnNetForce = 1.0;
  EXPECT_EQ(checkPair(p, "types 1-1"), "");
  p.frictionOnNetForce = 0.0;
  // given values are checked against the ranges: r_s > 0 (leave it out for off), eps_c in (0, 1]
  EXPECT_NE(checkValue(*findSpec("clayBondShearRatio"), 0.0, "types 1-1").find("(0, inf)"),
            std::string::npos);
  EXPECT_EQ(checkValue(*findSpec("clayBondShearRatio"), 0.2, "types 1-1"), "");
  EXPECT_NE(checkValue(*findSpec("clayCohesionStrainLimit"), 0.0, "types 1-1"), "");
  EXPECT_EQ(checkValue(*findSpec("clayCohesionStrainLimit"), 1.0, "types 1-1"), "");
  EXPECT_NE(checkValue(*findSpec("clayCohesionStrainLimit"), 1.5, "types 1-1"), "");
  EXPECT_STREQ(findSpec("clayBondShearRatio")->fallbackText, "off");
  p.brittleBond = 0.0;
  p.cohesion = 100e6; // attraction outgrowing plastic repulsion
  p.cohesionK3 = 0.01;
  EXPECT_NE(checkPair(p, "types 1-1").find("cohesion too strong"), std::string::npos);
}

// docs/reference/model_clay.md's parameter table is the one a user reads: every row
// must agree with kParameterSpecs (name, unit, layout, default or 'required',
// and a valid range that starts with the spec's), and no spec may be missing.
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

namespace {
std::vector<std::string> cells(const std::string &row) {
  std::vector<std::string> out;
  std::stringstream ss(row);
  std::string cell;
  std::getline(ss, cell, '|'); // before the first bar
  while (std::getline(ss, cell, '|')) {
    const auto a = cell.find_first_not_of(' ');
    const auto b = cell.find_last_not_of(' ');
    out.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
  }
  return out;
}
std::string docRange(std::string text) { // the docs write infinity as ∞
  for (auto p = text.find("inf"); p != std::string::npos; p = text.find("inf"))
    text.replace(p, 3, "∞");
  return text;
}
} // namespace

TEST(Parameters, DocsTableAgreesWithTheSpecs) {
  std::ifstream f(CLAY_SOURCE_DIR "/docs/reference/model_clay.md");
  ASSERT_TRUE(f) << "cannot read docs/reference/model_clay.md";
  std::map<std::string, std::vector<std::string>> rows;
  std::string line;
  while (std::getline(f, line))
    if (line.rfind("| `", 0) == 0) {
      const std::vector<std::string> c = cells(line);
      if (c.size() >= 6 && c[0].size() > 2 &&
          (c[3] == "peratomtype" || c[3] == "peratomtypepair" || c[3] == "scalar"))
        rows[c[0].substr(1, c[0].size() - 2)] = c;
    }
  for (const ParameterSpec &s : kParameterSpecs) {
    SCOPED_TRACE(s.name);
    auto it = rows.find(s.name);
    ASSERT_NE(it, rows.end()) << s.name << " has no row in the docs' parameter table";
    const std::vector<std::string> &c = it->second;
    EXPECT_EQ(c[2], s.unit);
    const char *layout = s.layout == Layout::PerType       ? "peratomtype"
                         : s.layout == Layout::PerTypePair ? "peratomtypepair"
                                                           : "scalar";
    EXPECT_EQ(c[3], layout);
    if (s.required)
      EXPECT_EQ(c[4], "required");
    else
      EXPECT_EQ(c[4].substr(0, fallbackString(s).size()), fallbackString(s))
          << "default in the docs: " << c[4];
    EXPECT_EQ(c[5].rfind(docRange(rangeText(s)), 0), 0u)
        << "range in the docs: " << c[5] << ", in the specs: " << docRange(rangeText(s));
    rows.erase(it);
  }
  for (const auto &r : rows)
    ADD_FAILURE() << "the docs list " << r.first << ", which model clay does not read";
}
