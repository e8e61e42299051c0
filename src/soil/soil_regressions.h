// The soil-property regressions of Table 2 and the soil data of Table 1 of
// López Bravo et al., exactly as printed. No LIGGGHTS include.
// gamma: dry bulk density, g/cm^3; w: gravimetric water content, % of dry weight.
#ifndef SOIL_REGRESSIONS_H
#define SOIL_REGRESSIONS_H

#include <string>
#include <vector>

namespace soil {

// One row of Table 2: coefficients a-d, the unit of the result, the printed
// form of the equation and the column "R, %" (negative when not printed).
struct Regression {
  std::string key;      // snake_case name, used by the coefficient file and JSON
  std::string name;     // as in Table 2
  std::string unit;     // as printed in Table 2
  std::string equation; // as printed in Table 2
  double a = 0, b = 0, c = 0, d = 0;
  double rPercent = -1;
};

// The six rows of Table 2, in the order printed.
struct Table2 {
  Regression youngsModulus; // E   = a + b*gamma + c*w^2 - d*w        [MPa]
  Regression shearStrength; // T   = a - b*w + c*gamma + d*w^2        [kPa]
  Regression cohesion;      // coh = a + b*gamma + c*w^2 - d*w        [kPa]
  Regression adhesion;      // adh = a + b*gamma + c*w                [kPa]
  Regression soilFriction;  // fs  = a + b*w - c*gamma + d*gamma^2    [printed kPa; degrees]
  Regression metalFriction; // fm  = a + b*ln(w)                      [printed none; degrees]
  std::vector<Regression *> rows();
  std::vector<const Regression *> rows() const;
};

// Table 2 as published.
Table2 publishedTable2();

// Values of the six regressions at (gamma, w); no checks, no unit changes.
struct MacroProperties {
  double youngsModulusMPa = 0;
  double shearStrengthKPa = 0;
  double cohesionKPa = 0;
  double adhesionKPa = 0;
  double soilFrictionDeg = 0;  // internal friction angle
  double metalFrictionDeg = 0; // soil-metal friction angle
};
MacroProperties evaluate(const Table2 &t, double gamma, double w);

// Table 1: Vertisol properties by depth.
struct SoilLayerData {
  double depthCm, gs, plasticLimit, liquidLimit, plasticityIndex, sand, silt, clay;
};
const std::vector<SoilLayerData> &table1();
double meanSpecificGravity(); // mean Gs of Table 1

// The range the regressions were fitted over (section 2.3).
constexpr double kGammaMin = 1.0, kGammaMax = 1.4;   // g/cm^3
constexpr double kWaterMin = 15.0, kWaterMax = 35.0; // %

} // namespace soil

#endif
