#include "soil_report.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace soil {

namespace {

std::string fmt(double v, const char *f = "%.6g") {
  if (!std::isfinite(v))
    return "null";
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

std::string jsonString(const std::string &s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\')
      out += '\\';
    out += c;
  }
  return out + "\"";
}

std::vector<Finding> allFindings(const SoilProfile &p) {
  std::vector<Finding> all = p.upper.findings;
  if (p.layered)
    for (Finding f : p.pan.findings) {
      f.text = "pan layer: " + f.text;
      all.push_back(f);
    }
  return all;
}

void tableRows(std::ostringstream &o, const ModelParameters &m) {
  char line[200];
  auto row = [&](const char *name, double v, const char *unit, const char *src) {
    std::snprintf(line, sizeof line, "  %-34s %14s %-8s %s\n", name, fmt(v).c_str(), unit, src);
    o << line;
  };
  o << "  Table 2 regressions at gamma = " << fmt(m.state.gamma)
    << " g/cm^3, w = " << fmt(m.state.water) << " %\n";
  row("Young's modulus E", m.macro.youngsModulusMPa, "MPa", "Table 2");
  row("shear strength T (not used)", m.macro.shearStrengthKPa, "kPa", "Table 2");
  row("soil cohesion c", m.macro.cohesionKPa, "kPa", "Table 2");
  row("soil adhesion", m.macro.adhesionKPa, "kPa", "Table 2");
  row("soil internal friction phi", m.macro.soilFrictionDeg, "deg", "Table 2 (an angle; its unit column says kPa)");
  row("soil-metal friction delta", m.macro.metalFrictionDeg, "deg", "Table 2 (an angle; its unit column says kPa)");
  o << "  soil state\n";
  row("wet bulk density", m.wetBulkDensity, "kg/m^3", "gamma (1 + w)");
  row("void ratio e", m.voidRatio, "-", "Gs/gamma - 1");
  row("degree of saturation S", m.saturation, "-", "w Gs / e");
  row("particle density", m.particleDensity, "kg/m^3", "wet bulk / (1 - packing porosity)");
  row("unconfined strength q_u", m.unconfinedStrengthKPa, "kPa", "2 c tan(45 + phi/2)");
  o << "  model clay parameters (soil-soil)\n";
  row("youngsModulus", m.youngsModulusPa, "Pa", "F x E (Table 2)");
  row("stiffness factor F", m.stiffnessFactor, "-", "contact E / Table 2 E");
  row("poissonsRatio", m.poissonsRatio, "-", "assumed (clay)");
  row("coefficientFriction", m.frictionSoil, "-", "tan(phi)");
  row("clayCohesion", m.cohesionSoilPa, "Pa", "c");
  row("clayElasticLimit", m.elasticLimit, "-", "q_u / (F E)");
  row("clayCohesionK3", m.cohesionK3Soil, "-", "2 eps_e tan(phi)^k4 / kappa");
  row("clayCohesionK4", m.cohesionK4, "-", "chosen");
  row("clayDampingRatio", m.dampingRatio, "-", "assumed");
  row("clayPlasticStiffnessRatio", m.plasticStiffnessRatio, "-", "assumed");
  row("clayBreakageLimit", m.breakageLimit, "-", "default (bond holds to separation)");
  row("clayBrittleBond", m.brittleBond, "-", "1: sliding breaks a bond, 0: the paper's law");
  o << "  model clay parameters (soil-tool)\n";
  row("coefficientFriction", m.frictionTool, "-", "tan(delta)");
  row("clayCohesion (adhesion)", m.adhesionToolPa, "Pa", "adhesion eq., w as fraction");
  row("clayCohesionK3", m.cohesionK3Tool, "-", "2 eps_e tan(delta)^k4 / kappa");
  row("tool youngsModulus", m.toolYoungsModulusPa, "Pa", "steel");
  row("tool poissonsRatio", m.toolPoissonsRatio, "-", "steel");
}

void jsonFields(std::ostringstream &o, const ModelParameters &m, const std::string &ind) {
  const std::pair<const char *, double> fields[] = {
      {"dry_bulk_density_g_cm3", m.state.gamma},
      {"water_content_percent", m.state.water},
      {"youngs_modulus_MPa", m.macro.youngsModulusMPa},
      {"shear_strength_kPa", m.macro.shearStrengthKPa},
      {"cohesion_kPa", m.macro.cohesionKPa},
      {"adhesion_kPa", m.macro.adhesionKPa},
      {"soil_friction_angle_deg", m.macro.soilFrictionDeg},
      {"metal_friction_angle_deg", m.macro.metalFrictionDeg},
      {"wet_bulk_density_kg_m3", m.wetBulkDensity},
      {"void_ratio", m.voidRatio},
      {"degree_of_saturation", m.saturation},
      {"particle_density_kg_m3", m.particleDensity},
      {"unconfined_strength_kPa", m.unconfinedStrengthKPa},
      {"youngs_modulus_Pa", m.youngsModulusPa},
      {"stiffness_factor", m.stiffnessFactor},
      {"poissons_ratio", m.poissonsRatio},
      {"coefficient_friction_soil", m.frictionSoil},
      {"clay_cohesion_Pa", m.cohesionSoilPa},
      {"clay_elastic_limit", m.elasticLimit},
      {"clay_cohesion_k3_soil", m.cohesionK3Soil},
      {"clay_cohesion_k4", m.cohesionK4},
      {"clay_damping_ratio", m.dampingRatio},
      {"clay_plastic_stiffness_ratio", m.plasticStiffnessRatio},
      {"clay_breakage_limit", m.breakageLimit},
      {"clay_brittle_bond", m.brittleBond},
      {"coefficient_friction_tool", m.frictionTool},
      {"tool_adhesion_Pa", m.adhesionToolPa},
      {"clay_cohesion_k3_tool", m.cohesionK3Tool},
      {"tool_youngs_modulus_Pa", m.toolYoungsModulusPa},
      {"tool_poissons_ratio", m.toolPoissonsRatio},
  };
  for (const auto &f : fields)
    o << ind << jsonString(f.first) << ": " << fmt(f.second, "%.10g") << ",\n";
}

} // namespace

std::string tableReport(const SoilProfile &p) {
  std::ostringstream o;
  o << "clay-soil: " << p.name << "\n";
  if (p.layered)
    o << "two-layer profile: upper layer from the surface to " << fmt(p.panTop)
      << " m, pan below\n\nupper layer\n";
  tableRows(o, p.upper);
  if (p.layered) {
    o << "\npan layer\n";
    tableRows(o, p.pan);
  }
  for (const std::string &r : p.userRows)
    o << "note: Table 2 row '" << r << "' replaced from the coefficient file\n";
  for (const Finding &f : allFindings(p))
    o << (f.error ? "ERROR: " : "WARNING: ") << f.text << "\n";
  return o.str();
}

std::string jsonReport(const SoilProfile &p) {
  std::ostringstream o;
  o << "{\n  \"name\": " << jsonString(p.name) << ",\n";
  if (p.layered) {
    o << "  \"pan_top_m\": " << fmt(p.panTop, "%.10g") << ",\n  \"upper\": {\n";
    std::ostringstream u;
    jsonFields(u, p.upper, "    ");
    std::string s = u.str();
    o << s.substr(0, s.size() - 2) << "\n  },\n  \"pan\": {\n";
    std::ostringstream q;
    jsonFields(q, p.pan, "    ");
    s = q.str();
    o << s.substr(0, s.size() - 2) << "\n  },\n";
  } else {
    jsonFields(o, p.upper, "  ");
  }
  o << "  \"user_coefficient_rows\": [";
  for (std::size_t i = 0; i < p.userRows.size(); ++i)
    o << (i ? ", " : "") << jsonString(p.userRows[i]);
  o << "],\n  \"warnings\": [";
  bool first = true;
  for (const Finding &f : allFindings(p))
    if (!f.error) {
      o << (first ? "" : ", ") << jsonString(f.text);
      first = false;
    }
  o << "],\n  \"errors\": [";
  first = true;
  for (const Finding &f : allFindings(p))
    if (f.error) {
      o << (first ? "" : ", ") << jsonString(f.text);
      first = false;
    }
  o << "]\n}\n";
  return o.str();
}

std::string liggghtsFragment(const SoilProfile &p, const std::string &commandLine) {
  const ModelParameters &u = p.upper;
  const ModelParameters &l = p.layered ? p.pan : p.upper;
  std::ostringstream o;
  o << "# model clay parameters for '" << p.name << "', written by: " << commandLine << "\n"
    << "# Do not edit by hand: regenerate with the command above (docs/soil-properties.md).\n"
    << "# Atom types: 1 = upper soil, 2 = lower soil, 3 = tool. SI units.\n";
  if (p.layered)
    o << "# Two-layer profile: type 1 from the surface to " << fmt(p.panTop) << " m depth (gamma "
      << fmt(u.state.gamma) << " g/cm^3, w " << fmt(u.state.water) << " %), type 2 below it (gamma "
      << fmt(l.state.gamma) << " g/cm^3, w " << fmt(l.state.water) << " %).\n";
  else
    o << "# One soil state for types 1 and 2: gamma " << fmt(u.state.gamma) << " g/cm^3, w "
      << fmt(u.state.water) << " %.\n";
  for (const std::string &r : p.userRows)
    o << "# Table 2 row '" << r << "' taken from the user's coefficient file.\n";
  for (const Finding &f : allFindings(p))
    o << "# " << (f.error ? "ERROR: " : "WARNING: ") << f.text << "\n";
  o << "\n";
  o << "# the steel tool's E = 200 GPa is above LIGGGHTS' 1 GPa sanity limit for SI units\n"
    << "hard_particles yes\n\n";
  o << "# particle density, kg/m^3: wet bulk density / (1 - packing porosity)\n"
    << "variable clayDensityUpper equal " << fmt(u.particleDensity, "%.6g") << "\n"
    << "variable clayDensityLower equal " << fmt(l.particleDensity, "%.6g") << "\n"
    << "# the soil state: dry bulk density gamma, g/cm^3, and water content w, % (packing checks)\n"
    << "variable clayDryDensityUpper equal " << fmt(u.state.gamma, "%.6g") << "\n"
    << "variable clayWaterUpper equal " << fmt(u.state.water, "%.6g") << "\n"
    << "variable clayDryDensityLower equal " << fmt(l.state.gamma, "%.6g") << "\n"
    << "variable clayWaterLower equal " << fmt(l.state.water, "%.6g") << "\n"
    << "# packing porosity n the particle density assumes, -\n"
    << "variable clayPackingPorosity equal " << fmt(u.packingPorosity, "%.6g") << "\n"
    << "# Young's modulus of the contacts, Pa (as youngsModulus below; for time-step estimates):\n"
    << "# the stiffness factor F, -, times Table 2's E\n"
    << "variable clayYoungsUpper equal " << fmt(u.youngsModulusPa, "%.6g") << "\n"
    << "variable clayYoungsLower equal " << fmt(l.youngsModulusPa, "%.6g") << "\n"
    << "variable clayStiffnessFactor equal " << fmt(u.stiffnessFactor, "%.6g") << "\n"
    << "# cohesion c and friction angle phi of the soil (Table 2), for Mohr-Coulomb checks\n"
    << "variable clayCohesionUpperKPa equal " << fmt(u.macro.cohesionKPa, "%.6g") << "\n"
    << "variable clayFrictionAngleUpperDeg equal " << fmt(u.macro.soilFrictionDeg, "%.6g") << "\n"
    << "variable clayCohesionLowerKPa equal " << fmt(l.macro.cohesionKPa, "%.6g") << "\n"
    << "variable clayFrictionAngleLowerDeg equal " << fmt(l.macro.soilFrictionDeg, "%.6g") << "\n"
    << "# unconfined compressive strength q_u = 2 c tan(45 + phi/2) of each layer, kPa: the\n"
    << "# preparation's compaction stress and the calibration's target (computed here only)\n"
    << "variable clayUcsUpperKPa equal " << fmt(u.unconfinedStrengthKPa, "%.10g") << "\n"
    << "variable clayUcsLowerKPa equal " << fmt(l.unconfinedStrengthKPa, "%.10g") << "\n"
    << "# depth of the top of the lower layer below the soil surface, m (0: one state)\n"
    << "variable clayPanTop equal " << fmt(p.layered ? p.panTop : 0.0, "%.6g") << "\n"
    << "# the prefix of every fix below (a deck replaces one: unfix " << kFragmentFixPrefix
    << "<property>, then its own fix)\n"
    << "variable clayFixPrefix string " << kFragmentFixPrefix << "\n\n";

  auto pairValue = [&](int i, int j, double ModelParameters::*soilField,
                       double ModelParameters::*toolField) {
    // soil-soil across the layer boundary takes the weaker (upper) layer's value
    if (i == 3 && j == 3)
      return u.*toolField;
    if (i == 3 || j == 3)
      return ((i == 2 || j == 2) ? l : u).*toolField;
    if (i == 2 && j == 2)
      return l.*soilField;
    return u.*soilField;
  };
  auto matrix = [&](const char *name, const char *comment, double ModelParameters::*soilField,
                    double ModelParameters::*toolField) {
    o << "# " << comment << "\n"
      << "fix " << kFragmentFixPrefix << name << " all property/global " << name << " peratomtypepair 3";
    for (int i = 1; i <= 3; ++i) {
      o << " &\n   ";
      for (int j = 1; j <= 3; ++j)
        o << " " << fmt(pairValue(i, j, soilField, toolField), "%.6g");
    }
    o << "\n";
  };
  o << "# E, Pa: the stiffness factor F times Table 2's Young's modulus (MPa x 1e6); tool: steel\n"
    << "fix " << kFragmentFixPrefix << "youngsModulus all property/global youngsModulus peratomtype "
    << fmt(u.youngsModulusPa, "%.6g") << " " << fmt(l.youngsModulusPa, "%.6g") << " "
    << fmt(u.toolYoungsModulusPa, "%.6g") << "\n"
    << "# nu, -: assumed for clay (not in Table 2); tool: steel\n"
    << "fix " << kFragmentFixPrefix << "poissonsRatio all property/global poissonsRatio peratomtype "
    << fmt(u.poissonsRatio) << " " << fmt(l.poissonsRatio) << " " << fmt(u.toolPoissonsRatio)
    << "\n";
  matrix("coefficientFriction",
         "mu, -: soil tan(phi), phi from Table 2 'soil friction' (deg); tool tan(delta), delta "
         "from 'metal friction' (deg)",
         &ModelParameters::frictionSoil, &ModelParameters::frictionTool);
  matrix("clayCohesion",
         "c, Pa: soil cohesion (Table 2); tool: Table 2 soil adhesion with w as a fraction "
         "(docs/soil-properties.md)",
         &ModelParameters::cohesionSoilPa, &ModelParameters::adhesionToolPa);
  matrix("clayElasticLimit", "eps_e, -: q_u/(F E) with q_u = 2 c tan(45 + phi/2)",
         &ModelParameters::elasticLimit, &ModelParameters::elasticLimit);
  matrix("clayCohesionK3",
         "k3, -: 2 eps_e tan(phi)^k4 / kappa (F_coh at the elastic limit = kappa c A_int)",
         &ModelParameters::cohesionK3Soil, &ModelParameters::cohesionK3Tool);
  matrix("clayCohesionK4", "k4, -: chosen 1", &ModelParameters::cohesionK4,
         &ModelParameters::cohesionK4);
  matrix("clayDampingRatio", "beta of eq. 5, -: assumed", &ModelParameters::dampingRatio,
         &ModelParameters::dampingRatio);
  matrix("clayPlasticStiffnessRatio", "k_p/k_n, -: assumed",
         &ModelParameters::plasticStiffnessRatio, &ModelParameters::plasticStiffnessRatio);
  matrix("clayBreakageLimit", "eps_b, -: bond holds until the particles separate",
         &ModelParameters::breakageLimit, &ModelParameters::breakageLimit);
  matrix("clayBrittleBond",
         "brittle bonds, 0 or 1: 0 a bond survives sliding (the paper's law), 1 sliding breaks it "
         "for good (clay-soil --brittle-bonds 1; docs/contact-model.md)",
         &ModelParameters::brittleBond, &ModelParameters::brittleBond);
  return o.str();
}

} // namespace soil
