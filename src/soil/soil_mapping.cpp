#include "soil_mapping.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace soil {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kWaterDensity = 1000.0; // kg/m^3
double deg2rad(double d) {
  return d * kPi / 180.0;
}

std::string num(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}
} // namespace

bool ModelParameters::hasErrors() const {
  for (const Finding &f : findings)
    if (f.error)
      return true;
  return false;
}

ModelParameters mapToModel(const Table2 &table, const SoilState &state, const MappingOptions &o) {
  if (!std::isfinite(state.gamma) || state.gamma <= 0)
    throw std::invalid_argument("dry bulk density must be a number > 0 g/cm^3, got " +
                                num(state.gamma));
  if (!std::isfinite(state.water) || state.water < 0)
    throw std::invalid_argument("water content must be a number >= 0 % of dry weight, got " +
                                num(state.water));
  ModelParameters p;
  p.state = state;
  const double g = state.gamma, w = state.water;
  auto warn = [&](const std::string &t) { p.findings.push_back({false, t}); };
  auto fail = [&](const std::string &t) { p.findings.push_back({true, t}); };

  if (g < kGammaMin || g > kGammaMax || w < kWaterMin || w > kWaterMax)
    warn("extrapolation: (gamma " + num(g) + " g/cm^3, w " + num(w) +
         " %) lies outside the range Table 2 was fitted over (gamma 1.0-1.4 g/cm^3, "
         "w 15-35 %)");

  p.macro = evaluate(table, g, w);
  const MacroProperties &m = p.macro;

  // Non-physical results of the equations the model uses are errors.
  if (!(m.youngsModulusMPa > 0))
    fail("Young's modulus equation (" + table.youngsModulus.equation +
         ") gives E = " + num(m.youngsModulusMPa) + " MPa <= 0");
  if (!(m.cohesionKPa >= 0))
    fail("soil cohesion equation (" + table.cohesion.equation +
         ") gives coh = " + num(m.cohesionKPa) + " kPa < 0");
  if (!(m.soilFrictionDeg > 0 && m.soilFrictionDeg < 90))
    fail("soil friction equation (" + table.soilFriction.equation +
         ") gives fs = " + num(m.soilFrictionDeg) + " deg, outside (0, 90) deg");
  if (!(m.metalFrictionDeg > 0 && m.metalFrictionDeg < 90))
    fail("metal friction equation (" + table.metalFriction.equation +
         ") gives fm = " + num(m.metalFrictionDeg) + " deg, outside (0, 90) deg");
  // The shear-strength equation is reported, not used (the model takes c and phi).
  if (!(m.shearStrengthKPa > 0))
    warn("non-physical: shear strength equation (" + table.shearStrength.equation +
         ") gives T = " + num(m.shearStrengthKPa) +
         " kPa <= 0 with w in %; not used by the model (it uses cohesion and friction)");

  // Soil state: wet bulk density, void ratio, saturation.
  const double gs = o.specificGravity;
  p.wetBulkDensity = g * (1.0 + w / 100.0) * kWaterDensity;
  p.voidRatio = gs / g - 1.0;
  p.saturation = p.voidRatio > 0 ? (w / 100.0) * gs / p.voidRatio : HUGE_VAL;
  if (!(p.voidRatio > 0))
    fail("dry bulk density " + num(g) + " g/cm^3 is not below the solid density Gs = " + num(gs) +
         " g/cm^3: no pore space");
  else if (p.saturation > 1.0)
    fail("impossible state: degree of saturation S = w Gs / e = " + num(p.saturation) + " > 1");
  // The DEM packing of porosity n must carry the soil's wet bulk density.
  p.packingPorosity = o.packingPorosity;
  p.particleDensity = p.wetBulkDensity / (1.0 - p.packingPorosity);

  // model clay, soil-soil
  // the contacts' modulus (Table 2's E, MPa, times the stiffness factor F, -), Pa
  p.stiffnessFactor = o.stiffnessFactor;
  p.youngsModulusPa = m.youngsModulusMPa * 1e6 * o.stiffnessFactor;
  p.poissonsRatio = o.poissonsRatio;
  p.frictionSoil = std::tan(deg2rad(m.soilFrictionDeg));
  p.cohesionSoilPa = m.cohesionKPa * 1e3;
  p.unconfinedStrengthKPa = 2.0 * m.cohesionKPa * std::tan(deg2rad(45.0 + m.soilFrictionDeg / 2));
  // eps_e = q_u / E of the contacts (kPa / kPa): the yield force at the elastic limit does
  // not depend on F, k3 below (proportional to eps_e) keeps k_c/k_n and the bond strength
  p.elasticLimit = m.youngsModulusMPa > 0
                       ? p.unconfinedStrengthKPa / (m.youngsModulusMPa * 1e3 * o.stiffnessFactor)
                       : 0.0;
  if (p.elasticLimit <= 0 || p.elasticLimit >= 1)
    fail("elastic limit q_u/E = " + num(p.elasticLimit) + " is outside (0, 1)");
  // k3 such that F_coh(delta_e) = kappa c A_int for equal spheres (docs):
  // (tan phi)^k4 / k3 = kappa / (2 eps_e)
  p.cohesionK4 = 1.0;
  p.cohesionK3Soil =
      std::pow(p.frictionSoil, p.cohesionK4) * 2.0 * p.elasticLimit / o.cohesionAreaFraction;
  p.dampingRatio = o.dampingRatio;
  p.plasticStiffnessRatio = o.plasticStiffnessRatio;
  p.breakageLimit = 0.0;
  p.brittleBond = o.brittleBonds;

  // model clay, soil-tool
  p.frictionTool = std::tan(deg2rad(m.metalFrictionDeg));
  // As printed (w in %), the adhesion equation gives 600-1500 kPa over the
  // tested range, many times the soil's own cohesion, which an interface
  // cannot carry. Read with w as a fraction it gives 2-14 kPa, rising with
  // moisture as soil-metal adhesion does: that reading is the one used.
  const Regression &ad = table.adhesion;
  const double adhesionFractionKPa = ad.a + ad.b * g + ad.c * (w / 100.0);
  p.adhesionToolPa = adhesionFractionKPa * 1e3;
  if (m.adhesionKPa > m.cohesionKPa)
    warn("questionable magnitude: soil adhesion equation (" + ad.equation + ") gives adh = " +
         num(m.adhesionKPa) + " kPa with w in %, more than the cohesion " + num(m.cohesionKPa) +
         " kPa; the tool adhesion used is the same equation with w as a fraction: " +
         num(adhesionFractionKPa) + " kPa");
  if (!(adhesionFractionKPa >= 0)) {
    fail("soil adhesion equation with w as a fraction gives " + num(adhesionFractionKPa) +
         " kPa < 0: no usable tool adhesion");
    p.adhesionToolPa = 0;
  } else if (adhesionFractionKPa > m.cohesionKPa && m.cohesionKPa >= 0) {
    warn("tool adhesion " + num(adhesionFractionKPa) + " kPa exceeds the cohesion " +
         num(m.cohesionKPa) +
         " kPa; capped at the cohesion (the soil shears beside the tool first)");
    p.adhesionToolPa = m.cohesionKPa * 1e3;
  }
  p.cohesionK3Tool =
      std::pow(p.frictionTool, p.cohesionK4) * 2.0 * p.elasticLimit / o.cohesionAreaFraction;
  p.toolYoungsModulusPa = o.toolYoungsModulusPa;
  p.toolPoissonsRatio = o.toolPoissonsRatio;
  return p;
}

} // namespace soil
