// From a soil state (dry bulk density, water content) to the parameters of
// model clay, through the Table 2 regressions. Every step is explained in
// docs/soil-properties.md. No LIGGGHTS include.
#ifndef SOIL_MAPPING_H
#define SOIL_MAPPING_H

#include "soil_regressions.h"

#include <string>
#include <vector>

namespace soil {

struct SoilState {
  double gamma = 0; // dry bulk density, g/cm^3
  double water = 0; // gravimetric water content, % of dry weight
};

// Assumptions the paper does not fix; each can be set on the command line.
struct MappingOptions {
  double specificGravity = meanSpecificGravity(); // Gs, - (Table 1 mean)
  double packingPorosity = 0.40;                  // porosity of the settled DEM packing, -
  double poissonsRatio = 0.35;                    // clay, not in Table 2
  double dampingRatio = 0.30;                     // beta of eq. 5
  double plasticStiffnessRatio = 0.5;             // k_p/k_n
  double cohesionAreaFraction = 0.5;  // kappa: F_coh at the elastic limit = kappa c A_int
  double toolYoungsModulusPa = 200e9; // steel
  double toolPoissonsRatio = 0.30;    // steel
  double brittleBonds = 0.0;          // 1: sliding breaks a bond (clayBrittleBond); 0: the paper's law
  // F: the contacts' modulus is F times Table 2's E, the elastic limit and k3 divided by F
  // (docs/soil-properties.md, stiffness factor): every contact force at a given stress is the
  // same, every deformation F times smaller; 1 is the paper's mapping
  double stiffnessFactor = 1.0;
};

struct Finding {
  bool error = false; // true: the parameters cannot be used
  std::string text;
};

struct ModelParameters {
  SoilState state;
  MacroProperties macro;
  // soil state
  double wetBulkDensity = 0;  // kg/m^3
  double voidRatio = 0;       // -
  double saturation = 0;      // degree of saturation, -
  double particleDensity = 0; // kg/m^3, so that the DEM packing has the wet bulk density
  double packingPorosity = 0; // -, the DEM packing's porosity that particleDensity assumes
  // model clay, soil-soil
  double youngsModulusPa = 0;        // the contacts' E: stiffnessFactor x Table 2's E
  double stiffnessFactor = 1.0;      // -
  double poissonsRatio = 0;
  double frictionSoil = 0;          // tan(phi)
  double cohesionSoilPa = 0;        // c
  double unconfinedStrengthKPa = 0; // q_u = 2 c tan(45 + phi/2)
  double elasticLimit = 0;          // q_u / E
  double cohesionK3Soil = 0;
  double cohesionK4 = 1.0;
  double dampingRatio = 0;
  double plasticStiffnessRatio = 0;
  double breakageLimit = 0;
  double brittleBond = 0; // clayBrittleBond, 0 or 1, soil-soil and soil-tool
  // model clay, soil-tool
  double frictionTool = 0;   // tan(delta)
  double adhesionToolPa = 0; // the value used: Table 2 adhesion, at most the cohesion
  double cohesionK3Tool = 0;
  double toolYoungsModulusPa = 0;
  double toolPoissonsRatio = 0;
  std::vector<Finding> findings;
  bool hasErrors() const;
};

// Throws std::invalid_argument for gamma <= 0, w < 0 or non-finite input.
ModelParameters mapToModel(const Table2 &table, const SoilState &state,
                           const MappingOptions &options);

} // namespace soil

#endif
