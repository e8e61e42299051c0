// One contact of the clay law in the engine's terms: the contact history
// LIGGGHTS keeps per neighbour, its sign conventions and its step counter in,
// the normal force, the shear force and the history out. Shared by the two
// contact loops, LIGGGHTS' generic one (through 'model clay' and
// 'tangential clay') and the plug-in's own (clay_pair_loop.h), so that both
// compute the same numbers in the same order. Translation only: the law is
// src/law/clay_law.h (docs/contact-model.md).
#ifndef CLAY_CONTACT_STEP_H
#define CLAY_CONTACT_STEP_H

#include "clay_law.h"

namespace clay {

// History layout of one contact, doubles from the model's offset:
// [0] plastic overlap delta_p, m; [1] maximum overlap delta_max, m;
// [2] last-touch step and bond state (encodeTouch). The shear spring, m,
// is three doubles at the tangential model's offset.
struct NormalStepResult {
  double total = 0.0;    // F_n on body a along the normal from b to a, N
  double strength = 0.0; // the Mohr-Coulomb shear strength of the contact, N
};

// The normal part of one step: starts a fresh contact (history and, when
// spring and moment are not null, the shear spring and the bond's bending
// moment), evaluates the law (eqs. 1, 2, 5, 6) and stores the history when
// updateHistory. vnEngine is LIGGGHTS' normal relative velocity (< 0 when the
// bodies approach), m/s.
inline NormalStepResult normalStep(const ContactConstants &k, double deltan, double vnEngine,
                                   double *hist, double *spring, long long step,
                                   bool updateHistory, double *moment = nullptr) {
  bool fresh = false;
  NormalHistory h = continueOrStart(hist[0], hist[1], hist[2], step, fresh);
  if (fresh) { // stored as the law started it, also when this pass updates no history
    hist[0] = h.plasticOverlap;
    hist[1] = h.maxOverlap;
    if (spring)
      freshShearSpring(spring);
    if (moment)
      freshShearSpring(moment); // (the same three zeros: a relaxed spring)
  }
  // LIGGGHTS' vn < 0 when approaching; the law's deltaDot > 0 when approaching
  const NormalForce f = normalForce(k, deltan, -vnEngine, h, updateHistory);
  if (updateHistory) {
    hist[0] = h.plasticOverlap;
    hist[1] = h.maxOverlap;
  }
  hist[2] = encodeTouch(step, h.bondState);
  NormalStepResult r;
  r.total = f.total;
  r.strength = shearStrength(k, f);
  return r;
}

// The shear part of one step (eqs. 3-5 with the Mohr-Coulomb limit): ks and
// etaS from the contact's constants, strength from normalStep. For a pair
// whose bonds break in shear (breaking is the pair's coefficients, else null)
// the normal force of this step is evaluated again from the history
// normalStep left, at the same overlap and without a history update: the same
// repulsion and attraction, so the bond rule sees what the normal part did.
// kc are the pair's constants then (the generic loop's tangential model does
// not get them from the normal one).
inline void shearStep(double ks, double etaS, double strength, const PairCoefficients *breaking,
                      const ContactConstants *kc, double deltan, const double en[3],
                      const double vt[3], double dt, bool updateHistory, double *hist,
                      double *spring, double ft[3]) {
  if (!breaking || !breaking->breaksInShear) {
    ContactConstants k;
    k.ks = ks;
    k.etaS = etaS;
    shearForce(k, strength, en, vt, dt, updateHistory, spring, ft);
    return;
  }
  NormalHistory h;
  h.plasticOverlap = hist[0];
  h.maxOverlap = hist[1];
  h.bondState = touchBondState(hist[2]);
  const double stateBefore = h.bondState;
  const NormalForce f = normalForce(*kc, deltan, 0.0, h, false);
  bondedShearForce(*kc, f, true, h, en, vt, dt, updateHistory, spring, ft);
  if (h.bondState == kBroken && stateBefore == kBonded)
    hist[2] = encodeTouch(touchStep(hist[2]), kBroken);
}

// The bodies no longer overlap (within the engine's contact distance): the
// contact ends and a new one starts fresh.
inline void endContact(double *hist, double *spring) {
  hist[0] = hist[1] = hist[2] = 0.0;
  if (spring)
    spring[0] = spring[1] = spring[2] = 0.0;
}

} // namespace clay

#endif
