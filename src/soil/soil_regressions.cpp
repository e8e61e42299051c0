#include "soil_regressions.h"

#include <cmath>

namespace soil {

std::vector<Regression *> Table2::rows() {
  return {&youngsModulus, &shearStrength, &cohesion, &adhesion, &soilFriction, &metalFriction};
}
std::vector<const Regression *> Table2::rows() const {
  return {&youngsModulus, &shearStrength, &cohesion, &adhesion, &soilFriction, &metalFriction};
}

Table2 publishedTable2() {
  Table2 t;
  // clang-format off
  t.youngsModulus = {"youngs_modulus", "Young's Modulus", "MPa", "E = a + b*gamma + c*wet^2 - d*wet",  82.1,  89.8,  0.15, 10.3, 95.2};
  t.shearStrength = {"shear_strength", "Shear strength",  "kPa", "T = a - b*wet + c*gamma + d*wet^2", 216.0, 229.0, 164.0,  3.9, 94.6};
  t.cohesion      = {"cohesion",       "Soil cohesion",   "kPa", "coh = a + b*gamma + c*wet^2 - d*wet", 105.0, 115.0, 0.2, 12.3, 96.3};
  t.adhesion      = {"adhesion",       "Soil adhesion",   "kPa", "adh = a + b*gamma + c*wet",        -13.0,   8.5,  42.0,  0.0, 96.7};
  t.soilFriction  = {"soil_friction",  "Soil friction",   "kPa", "fs = a + b*wet - c*gamma + d*gamma^2", 22.1, 0.5, 37.5, 16.4, 94.3};
  t.metalFriction = {"metal_friction", "Metal friction",  "",    "fm = a + b*ln(wet)",              -23.6,  12.9,   0.0,  0.0, -1.0};
  // clang-format on
  return t;
}

MacroProperties evaluate(const Table2 &t, double g, double w) {
  MacroProperties m;
  const Regression &e = t.youngsModulus, &s = t.shearStrength, &c = t.cohesion, &a = t.adhesion,
                   &f = t.soilFriction, &fm = t.metalFriction;
  m.youngsModulusMPa = e.a + e.b * g + e.c * w * w - e.d * w;
  m.shearStrengthKPa = s.a - s.b * w + s.c * g + s.d * w * w;
  m.cohesionKPa = c.a + c.b * g + c.c * w * w - c.d * w;
  m.adhesionKPa = a.a + a.b * g + a.c * w;
  m.soilFrictionDeg = f.a + f.b * w - f.c * g + f.d * g * g;
  m.metalFrictionDeg = fm.a + fm.b * std::log(w);
  return m;
}

const std::vector<SoilLayerData> &table1() {
  // depth cm, Gs, PL %, LL %, PI %, sand %, silt %, clay % (Table 1; the
  // 30 cm sand entry is printed as a garbled "6", read as 6)
  static const std::vector<SoilLayerData> rows = {
      {15, 2.60, 18.6, 63.5, 44.9, 7, 27, 66},
      {30, 2.64, 28.6, 78.9, 50.3, 6, 29, 66},
      {50, 2.62, 17.2, 67.9, 50.7, 8, 29, 63},
  };
  return rows;
}

double meanSpecificGravity() {
  double sum = 0;
  for (const SoilLayerData &l : table1())
    sum += l.gs;
  return sum / static_cast<double>(table1().size());
}

} // namespace soil
