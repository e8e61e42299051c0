// The soils the law's tests (tier 1) are written against: one definition for every test file.
#ifndef CLAY_TEST_SOILS_H
#define CLAY_TEST_SOILS_H

#include "clay_law.h"

namespace clay_test {

// An elastic-frictional soil: E 50 MPa, nu 0.3, mu 0.5, no damping, no cohesion, elastic to
// half the contact's D_eq (never plastic in these tests).
inline clay::ClayParameters elasticSoil() {
  clay::ClayParameters p;
  p.youngsA = p.youngsB = 50e6;
  p.poissonA = p.poissonB = 0.3;
  p.dampingRatio = 0.0;
  p.friction = 0.5;
  p.cohesion = 0.0;
  p.elasticLimit = 0.5;
  return p;
}

// The same with a bond: c 100 kPa, k3 0.01, k4 1; plastic past eps_e 0.001 at lambda_p 0.5;
// bonded once pressed past eps_b 0.00005 (for two 5 mm spheres: 1e-5 m and 5e-7 m).
inline clay::ClayParameters cohesiveSoil() {
  clay::ClayParameters p = elasticSoil();
  p.cohesion = 100e3;
  p.cohesionK3 = 0.01;
  p.cohesionK4 = 1.0;
  p.elasticLimit = 0.001;
  p.plasticStiffnessRatio = 0.5;
  p.breakageLimit = 0.00005;
  return p;
}

} // namespace clay_test

#endif
