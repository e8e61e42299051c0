// Table 2 regressions at hand-computed points, the domain and physics checks,
// the mapping and the user coefficient file.
#include "soil_coefficients_file.h"
#include "soil_mapping.h"
#include "soil_regressions.h"
#include "soil_report.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using namespace soil;

namespace {
bool hasFinding(const ModelParameters &p, const std::string &word, bool error) {
  for (const Finding &f : p.findings)
    if (f.error == error && f.text.find(word) != std::string::npos)
      return true;
  return false;
}
} // namespace

TEST(Table2, PublishedCoefficients) {
  const Table2 t = publishedTable2();
  EXPECT_DOUBLE_EQ(t.youngsModulus.a, 82.1);
  EXPECT_DOUBLE_EQ(t.youngsModulus.d, 10.3);
  EXPECT_DOUBLE_EQ(t.shearStrength.b, 229);
  EXPECT_DOUBLE_EQ(t.cohesion.c, 0.2);
  EXPECT_DOUBLE_EQ(t.adhesion.a, -13);
  EXPECT_DOUBLE_EQ(t.soilFriction.d, 16.4);
  EXPECT_DOUBLE_EQ(t.metalFriction.b, 12.9);
  EXPECT_DOUBLE_EQ(t.cohesion.rPercent, 96.3);
  EXPECT_LT(t.metalFriction.rPercent, 0); // not printed
}

TEST(Table2, HandComputedPoints) {
  const Table2 t = publishedTable2();
  const MacroProperties hard = evaluate(t, 1.4, 10);
  EXPECT_NEAR(hard.youngsModulusMPa, 119.82, 1e-9); // 82.1 + 125.72 + 15 - 103
  EXPECT_NEAR(hard.cohesionKPa, 163.0, 1e-9);       // 105 + 161 + 20 - 123
  EXPECT_NEAR(hard.shearStrengthKPa, 216 - 2290 + 229.6 + 390, 1e-9);
  EXPECT_NEAR(hard.adhesionKPa, -13 + 11.9 + 420, 1e-9);
  EXPECT_NEAR(hard.soilFrictionDeg, 22.1 + 5 - 52.5 + 16.4 * 1.96, 1e-9);
  EXPECT_NEAR(hard.metalFrictionDeg, -23.6 + 12.9 * std::log(10.0), 1e-9);
  const MacroProperties friable = evaluate(t, 1.2, 18);
  EXPECT_NEAR(friable.youngsModulusMPa, 53.06, 1e-9);
  EXPECT_NEAR(friable.cohesionKPa, 105 + 138 + 64.8 - 221.4, 1e-9);
  const MacroProperties wet = evaluate(t, 1.1, 30);
  EXPECT_NEAR(wet.youngsModulusMPa, 82.1 + 98.78 + 135 - 309, 1e-9);
}

TEST(Table2, ShearStrengthAsPrintedIsNegativeOverTheTestedRange) {
  const Table2 t = publishedTable2();
  for (double g = 1.0; g <= 1.4001; g += 0.1)
    for (double w = 15; w <= 35; w += 1)
      EXPECT_LT(evaluate(t, g, w).shearStrengthKPa, 0) << g << " " << w;
}

TEST(Table1, Data) {
  ASSERT_EQ(table1().size(), 3u);
  EXPECT_DOUBLE_EQ(table1()[1].gs, 2.64);
  EXPECT_DOUBLE_EQ(table1()[2].liquidLimit, 67.9);
  EXPECT_NEAR(meanSpecificGravity(), 2.62, 1e-12);
}

TEST(Mapping, HardDryIsAnExtrapolation) {
  const ModelParameters p = mapToModel(publishedTable2(), {1.4, 10}, MappingOptions());
  EXPECT_TRUE(hasFinding(p, "extrapolation", false));
  EXPECT_TRUE(hasFinding(p, "shear strength", false));
  EXPECT_FALSE(p.hasErrors());
  const ModelParameters in = mapToModel(publishedTable2(), {1.2, 18}, MappingOptions());
  EXPECT_FALSE(hasFinding(in, "extrapolation", false));
}

TEST(Mapping, ModelParameters) {
  MappingOptions o;
  const ModelParameters p = mapToModel(publishedTable2(), {1.4, 10}, o);
  EXPECT_NEAR(p.youngsModulusPa, 119.82e6, 1e-3);
  EXPECT_NEAR(p.cohesionSoilPa, 163e3, 1e-6);
  EXPECT_NEAR(p.frictionSoil, std::tan(p.macro.soilFrictionDeg * M_PI / 180), 1e-12);
  EXPECT_NEAR(p.frictionTool, std::tan(p.macro.metalFrictionDeg * M_PI / 180), 1e-12);
  EXPECT_NEAR(p.wetBulkDensity, 1540, 1e-9);
  EXPECT_NEAR(p.particleDensity, 1540 / 0.6, 1e-9);
  EXPECT_NEAR(p.voidRatio, 2.62 / 1.4 - 1, 1e-12);
  const double qu = 2 * 163 * std::tan((45 + p.macro.soilFrictionDeg / 2) * M_PI / 180);
  EXPECT_NEAR(p.unconfinedStrengthKPa, qu, 1e-9);
  EXPECT_NEAR(p.elasticLimit, qu / 119.82e3, 1e-12);
  // k3 makes F_coh at the elastic limit = kappa c A_int for equal spheres
  EXPECT_NEAR(std::pow(p.frictionSoil, p.cohesionK4) / p.cohesionK3Soil,
              o.cohesionAreaFraction / (2 * p.elasticLimit), 1e-9);
  // tool adhesion: the adhesion equation with w as a fraction (docs)
  EXPECT_NEAR(p.adhesionToolPa, (-13 + 8.5 * 1.4 + 42 * 0.1) * 1e3, 1e-6);
  EXPECT_TRUE(hasFinding(p, "questionable magnitude", false));
}

// The stiffness factor F scales the contacts' modulus by F and the elastic limit and k3 by
// 1/F: k_c/k_n (2 s/S, s = c tan^k4/k3, S proportional to E) and the yield force k_n eps_e D
// stay, so every force at a given stress is the same; what the soil state says (q_u, c, the
// density) does not move.
TEST(Mapping, StiffnessFactorScalesTheContactsNotTheSoil) {
  MappingOptions o;
  const ModelParameters p1 = mapToModel(publishedTable2(), {1.4, 10}, o);
  o.stiffnessFactor = 10;
  const ModelParameters p10 = mapToModel(publishedTable2(), {1.4, 10}, o);
  EXPECT_NEAR(p10.youngsModulusPa / p1.youngsModulusPa, 10, 1e-12);
  EXPECT_NEAR(p10.elasticLimit * 10 / p1.elasticLimit, 1, 1e-12);
  EXPECT_NEAR(p10.cohesionK3Soil * 10 / p1.cohesionK3Soil, 1, 1e-12);
  EXPECT_NEAR(p10.cohesionK3Tool * 10 / p1.cohesionK3Tool, 1, 1e-12);
  EXPECT_NEAR(p10.youngsModulusPa * p10.elasticLimit, p1.youngsModulusPa * p1.elasticLimit, 1e-6);
  EXPECT_EQ(p10.unconfinedStrengthKPa, p1.unconfinedStrengthKPa);
  EXPECT_EQ(p10.cohesionSoilPa, p1.cohesionSoilPa);
  EXPECT_EQ(p10.particleDensity, p1.particleDensity);
  EXPECT_EQ(p10.stiffnessFactor, 10);
}

TEST(Mapping, NonPhysicalValuesAreErrorsNamingTheEquation) {
  // E(0.8, 40) < 0
  const ModelParameters p = mapToModel(publishedTable2(), {0.8, 40}, MappingOptions());
  EXPECT_TRUE(p.hasErrors());
  EXPECT_TRUE(hasFinding(p, "Young's modulus equation", true));
  // metal friction: ln(w) at w = 5 % gives fm < 0
  const ModelParameters q = mapToModel(publishedTable2(), {1.2, 5}, MappingOptions());
  EXPECT_TRUE(hasFinding(q, "metal friction equation", true));
  // saturation above 1
  const ModelParameters s = mapToModel(publishedTable2(), {1.4, 34}, MappingOptions());
  EXPECT_TRUE(hasFinding(s, "saturation", true));
}

TEST(Mapping, RejectsBadStates) {
  const Table2 t = publishedTable2();
  EXPECT_THROW(mapToModel(t, {0.0, 10}, MappingOptions()), std::invalid_argument);
  EXPECT_THROW(mapToModel(t, {-1.0, 10}, MappingOptions()), std::invalid_argument);
  EXPECT_THROW(mapToModel(t, {1.2, -0.1}, MappingOptions()), std::invalid_argument);
  EXPECT_THROW(mapToModel(t, {NAN, 10}, MappingOptions()), std::invalid_argument);
}

TEST(CoefficientFile, ReplacesRowsAndRejectsNonsense) {
  Table2 t = publishedTable2();
  const auto set = applyCoefficientsText("# my soil\nyoungs_modulus 10 20 0 0.5  # E\n"
                                         "metal_friction 5 1\n",
                                         "mine.txt", t);
  ASSERT_EQ(set.size(), 2u);
  EXPECT_DOUBLE_EQ(t.youngsModulus.a, 10);
  EXPECT_DOUBLE_EQ(t.youngsModulus.d, 0.5);
  EXPECT_DOUBLE_EQ(t.metalFriction.a, 5);
  EXPECT_DOUBLE_EQ(t.cohesion.a, 105); // untouched
  EXPECT_NEAR(evaluate(t, 1.0, 20).youngsModulusMPa, 10 + 20 - 10, 1e-12);
  Table2 u = publishedTable2();
  EXPECT_THROW(applyCoefficientsText("bogus 1 2\n", "f", u), std::runtime_error);
  EXPECT_THROW(applyCoefficientsText("cohesion 1 x\n", "f", u), std::runtime_error);
  EXPECT_THROW(applyCoefficientsText("cohesion 1\n", "f", u), std::runtime_error);
  EXPECT_THROW(applyCoefficientsFile("/nonexistent/file", u), std::runtime_error);
  try {
    applyCoefficientsText("\n\ncohesion 1 2 3 4 5\n", "f.txt", u);
    FAIL();
  } catch (const std::runtime_error &e) {
    EXPECT_NE(std::string(e.what()).find("f.txt:3"), std::string::npos);
  }
}

TEST(Report, JsonAndFragmentCarryTheWarnings) {
  SoilProfile p;
  p.name = "hard-dry";
  p.table = publishedTable2();
  p.upper = mapToModel(p.table, {1.4, 10}, MappingOptions());
  const std::string j = jsonReport(p);
  EXPECT_NE(j.find("\"youngs_modulus_MPa\": 119.82"), std::string::npos);
  EXPECT_NE(j.find("\"cohesion_kPa\": 163"), std::string::npos);
  EXPECT_NE(j.find("extrapolation"), std::string::npos);
  const std::string f = liggghtsFragment(p, "clay-soil --density 1.4 --water 10");
  EXPECT_NE(f.find("# WARNING: extrapolation"), std::string::npos);
  EXPECT_NE(f.find("property/global youngsModulus peratomtype 1.1982e+08 1.1982e+08 2e+11"),
            std::string::npos);
  EXPECT_NE(f.find("clayCohesion peratomtypepair 3"), std::string::npos);
}
