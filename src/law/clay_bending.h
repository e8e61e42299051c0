// Bond bending: a bonded contact that resists the rolling of its spheres on each other, as a
// parallel bond carries a moment (Potyondy & Cundall 2004, Int. J. Rock Mech. Min. Sci.
// 41(8), eqs. 7-13). An option of the clay law, off by default (clayBondBendingRatio 0):
// the paper's law has no moment at a contact, so bonded spheres roll freely on each other.
// Pure C++ over plain structs; the adapter is 'rolling_friction clay'
// (src/liggghts/rolling_model_clay.h). Derivation: docs/contact-model.md, bond bending.
#ifndef CLAY_BENDING_H
#define CLAY_BENDING_H

#include "clay_law.h"

#include <cmath>

namespace clay {

// Constants of one contact's bending spring, from the pair's coefficients and the contact's
// normal spring kn (eq. 2). All zero when the option is off.
struct BendingConstants {
  double kr = 0.0;                   // bending spring, N m/rad
  double etaR = 0.0;                 // bending dashpot, N m s/rad
  double strengthPerRepulsion = 0.0; // the bond's bending strength over F_rep, m
};

// The bond is a disc of radius a = lambda_b R_min (clayBondRadiusRatio lambda_b; R_min the
// smaller radius, the sphere's on a wall: eq. 2's interaction area is pi R_min^2) that
// carries the contact's normal spring kn spread evenly over it, kn/A per unit area. Its
// bending spring is then that stiffness times the disc's second moment of area,
//   kr = (kn / A) I = kn a^2 / 4,   A = pi a^2, I = pi a^4 / 4,   N m/rad
// (Potyondy & Cundall's k_n-bar I). Its bending strength follows from the stress at the
// disc's edge, sigma = -F_net/A + |M| a/I with F_net = F_rep - F_coh the net compression:
// the law's bond holds a tension of F_coh at F_rep = 0 (eq. 6), a tensile strength F_coh/A,
// so the edge fails when |M| a/I > (F_coh + F_net)/A = F_rep/A, that is
//   |M| > M_b = r_b F_rep a / 4,   N m,
// with r_b = 1 for a disc of the bond's own tensile strength (clayBondBendingRatio r_b
// scales it, as clayBondShearRatio scales the shear strength). At zero net load
// (F_rep = F_coh) M_b = r_b F_coh a/4; compression adds to it, tension takes from it.
// The dashpot has the contact's damping ratio beta (eq. 5): etaR = 2 beta sqrt(I_eff kr),
// I_eff = 0.4 m_eff R_min^2 (exact for equal spheres, I/2 of each, and for a sphere on a
// wall, its own I; an estimate for unequal spheres). The rotation's frequency,
// kr/I_eff = 0.625 lambda_b^2 kn/m_eff, stays below the normal spring's, so the time step
// of the normal law (dt = t_c/15) covers it.
inline BendingConstants bendingConstants(const PairCoefficients &c, const ContactConstants &k,
                                         double ra, double rb, double meff) {
  BendingConstants b;
  if (!(c.bondBendingRatio > 0.0))
    return b;
  const double rMin = rb <= 0.0 ? ra : (ra < rb ? ra : rb);
  const double a = c.bondRadiusRatio * rMin;
  b.kr = 0.25 * k.kn * a * a;
  b.etaR = 2.0 * c.dampingRatio * std::sqrt(0.4 * meff * rMin * rMin * b.kr);
  b.strengthPerRepulsion = 0.25 * c.bondBendingRatio * a;
  return b;
}

// One step of the bending spring of a contact (incremental, as the shear spring of eq. 3):
//   moment: the spring's moment on body a, N m, history, in/out (on body b: minus it)
//   f: this step's normal force (the repulsion sets the strength); bondState: the bond's
//   en: unit normal from b to a; wrel: omega_a - omega_b, rad/s; dt: time step, s
//   torque: the moment on body a, N m, out: the spring plus the dashpot
// Only the bending part of the relative rotation, wrel less its component along en, loads
// the spring (the twist stays free, as in the paper's law); the spring is kept in the
// contact's current tangent plane. While the bond holds and |M| <= M_b the contact carries
// M; when |M| would exceed M_b the bond breaks for good in that step (returned true, the
// caller sets kBroken: the attraction is gone from the next step on, as a bond broken in
// shear), and its moment is gone with it. A contact without a bond (never bonded, broken,
// or the option off) carries no moment: its spheres roll freely, the paper's law. Without a
// history update nothing is stored and nothing breaks; a moment beyond M_b is then not
// applied.
inline bool bendingMoment(const BendingConstants &b, const NormalForce &f, double bondState,
                          const double en[3], const double wrel[3], double dt, bool updateHistory,
                          double moment[3], double torque[3]) {
  torque[0] = torque[1] = torque[2] = 0.0;
  if (bondState != kBonded || !(f.cohesive > 0.0) || !(b.kr > 0.0)) {
    if (updateHistory)
      moment[0] = moment[1] = moment[2] = 0.0;
    return false;
  }
  const double wn = wrel[0] * en[0] + wrel[1] * en[1] + wrel[2] * en[2];
  const double wb[3] = {wrel[0] - wn * en[0], wrel[1] - wn * en[1], wrel[2] - wn * en[2]};
  double m[3] = {moment[0], moment[1], moment[2]};
  if (updateHistory) {
    for (int d = 0; d < 3; ++d)
      m[d] -= b.kr * wb[d] * dt;
    const double mn = m[0] * en[0] + m[1] * en[1] + m[2] * en[2];
    for (int d = 0; d < 3; ++d)
      m[d] -= mn * en[d];
  }
  const double strength = b.strengthPerRepulsion * f.repulsive;
  if (m[0] * m[0] + m[1] * m[1] + m[2] * m[2] > strength * strength) {
    if (updateHistory)
      moment[0] = moment[1] = moment[2] = 0.0;
    return updateHistory;
  }
  for (int d = 0; d < 3; ++d)
    torque[d] = m[d] - b.etaR * wb[d];
  if (updateHistory)
    for (int d = 0; d < 3; ++d)
      moment[d] = m[d];
  return false;
}

} // namespace clay

#endif
