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
  EXPECT_EQ(required, 6);
  for (const char *n : {"youngsModulus", "poissonsRatio", "coefficientFriction", "clayDampingRatio",
                        "clayCohesion", "clayElasticLimit"})
    EXPECT_TRUE(findSpec(n)->required) << n;
  for (const ParameterSpec &s : kParameterSpecs)
    if (!s.required) {
      EXPECT_TRUE(inRange(s, s.fallback)) << s.name << " default outside its own range";
    }
  EXPECT_NE(missingMessage(*findSpec("clayCohesion")).find("peratomtypepair"), std::string::npos);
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
  p.brittleBond = 0.0;
  p.cohesion = 100e6; // attraction outgrowing plastic repulsion
  p.cohesionK3 = 0.01;
  EXPECT_NE(checkPair(p, "types 1-1").find("cohesion too strong"), std::string::npos);
}
