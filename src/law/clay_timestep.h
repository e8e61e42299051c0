// The stiffest contact that the particles of a run can make, and the time
// step it allows: a bound from the per-type extremes of the particles
// (largest radius/mass), so the adapter can check a deck's time step before
// it runs. Pure C++, no LIGGGHTS include (docs/contact-model.md, time step).
#ifndef CLAY_TIMESTEP_H
#define CLAY_TIMESTEP_H

#include "clay_law.h"

#include <cmath>
#include <vector>

namespace clay {

struct StiffestContact {
  double omega2 = 0.0;         // kn/meff of the stiffest contact, 1/s^2 (0: no particles)
  double stabilityLimit = 0.0; // largest stable dt over all contacts, s (inf: none)
  double contactDuration = 0.0; // t_c = pi/omega of the stiffest contact, s
  int typeA = 0, typeB = 0;    // its types (typeB: the wall's when wall)
  bool wall = false;
};

// coefficients: (ntypes+1)^2 pair coefficients, index i*(ntypes+1)+j (types 1..ntypes).
// radiusPerMass[t] (t = 1..ntypes): the largest r/m (m/kg) of the particles of
// type t, 0 when there is none. The bounds, with kn from contactConstants:
//   sphere a - sphere b: kn/meff = S pi rmin^2/(ra+rb) (1/ma + 1/mb)
//                        <= S pi/2 (ra/ma + rb/mb) <= S pi/2 (X_a + X_b),
//                        exact for two equal spheres (the smallest of a type);
//   sphere a - wall b:   kn/m = S_wall pi ra/ma <= S_wall pi X_a,
// with S = stiffnessModulus, S_wall = wallStiffnessModulus. A wall contact is
// checked against every type as the wall's, since the law cannot tell which
// types the walls of a deck use.
inline StiffestContact stiffestContact(const std::vector<PairCoefficients> &coefficients,
                                       const std::vector<double> &radiusPerMass, int ntypes) {
  StiffestContact s;
  s.stabilityLimit = HUGE_VAL;
  const auto consider = [&](double omega2, double beta, int a, int b, bool wall) {
    if (!(omega2 > 0.0))
      return;
    const double omega = std::sqrt(omega2);
    const double limit = 2.0 / omega * (std::sqrt(1.0 + beta * beta) - beta);
    if (limit < s.stabilityLimit)
      s.stabilityLimit = limit;
    if (omega2 > s.omega2) {
      s.omega2 = omega2;
      s.contactDuration = kPi / omega;
      s.typeA = a;
      s.typeB = b;
      s.wall = wall;
    }
  };
  for (int a = 1; a <= ntypes; ++a) {
    const double xa = radiusPerMass[a];
    if (!(xa > 0.0))
      continue;
    for (int b = 1; b <= ntypes; ++b) {
      const PairCoefficients &c = coefficients[a * (ntypes + 1) + b];
      consider(c.wallStiffnessModulus * kPi * xa, c.dampingRatio, a, b, true);
      const double xb = radiusPerMass[b];
      if (b >= a && xb > 0.0)
        consider(c.stiffnessModulus * kPi * 0.5 * (xa + xb), c.dampingRatio, a, b, false);
    }
  }
  return s;
}

} // namespace clay

#endif
