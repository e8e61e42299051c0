// The clay contact law of López Bravo, Tijskens, Herrera Suárez & Ramon
// ("DEM simulation of clay soil de-compaction by subsoiling"), section 2.1,
// as plain C++ over plain structs: no LIGGGHTS include, header-only so that
// the LIGGGHTS adapter can inline it and a LIGGGHTS source tree can compile it.
//
// Units are SI throughout: m, s, kg, N, Pa. Overlap delta > 0 means the two
// bodies interpenetrate. The dimensional corrections to the printed equations
// (eq. 2 denominator, eq. 5, eq. 6) are derived in docs/contact-model.md.
#ifndef CLAY_LAW_H
#define CLAY_LAW_H

#include <cmath>

namespace clay {

constexpr double kPi = 3.14159265358979323846;

// Material parameters of one contact pair (type a against type b), as the
// user gives them. Names in comments are the fix property/global names.
struct ClayParameters {
  double youngsA = 0.0;               // E_a, Pa            (youngsModulus)
  double youngsB = 0.0;               // E_b, Pa            (youngsModulus)
  double poissonA = 0.0;              // nu_a, -            (poissonsRatio)
  double poissonB = 0.0;              // nu_b, -            (poissonsRatio)
  double alphaK = 1.0;                // alpha_k of eqs. 2/4 (clayStiffnessAlpha)
  double betaK = 1.0;                 // beta_k of eq. 2     (clayStiffnessBeta)
  double gammaK = 1.0;                // gamma_k of eq. 2    (clayStiffnessGamma)
  double dampingRatio = 0.0;          // beta of eq. 5, -   (clayDampingRatio)
  double friction = 0.0;              // mu = tan(phi_mu)   (coefficientFriction)
  double cohesion = 0.0;              // c of eq. 6, Pa     (clayCohesion)
  double cohesionK3 = 1.0;            // k3 of eq. 6, -     (clayCohesionK3)
  double cohesionK4 = 1.0;            // k4 of eq. 6, -     (clayCohesionK4)
  double elasticLimit = 0.5;          // eps_e = delta/D_eq (clayElasticLimit)
  double plasticStiffnessRatio = 0.5; // k_p/k_n, -        (clayPlasticStiffnessRatio)
  double breakageLimit = 0.0;         // eps_b = delta/D_eq (clayBreakageLimit)
  double brittleBond = 0.0;           // 1: a bond breaks when its contact slides (clayBrittleBond)
  // options for a soil weak in tension and not too strong in shear (docs/contact-model.md,
  // shear options); their defaults give the paper's law
  double frictionOnNetForce = 0.0;  // 1: Coulomb friction on max(0, F_rep - F_coh) (clayFrictionOnNetForce)
  double bondShearRatio = 0.0;      // r_s > 0: bond shear strength r_s F_coh, then it breaks (clayBondShearRatio)
  double cohesionStrainLimit = 1.0; // eps_c: F_coh = kc min(delta_max, eps_c D_eq) (clayCohesionStrainLimit)
  double bondGrowth = 1.0;          // 0: bonds keep the strength they have, none form (clayBondGrowth)
  double bondTensileStrength = 0.0; // sigma_t, Pa: a bond's F_coh >= sigma_t A_int (clayBondTensileStrength)
  // a bond that resists bending (src/law/clay_bending.h; 'rolling_friction clay'): off at r_b 0
  double bondBendingRatio = 0.0; // r_b: bending strength r_b F_rep a/4 (clayBondBendingRatio)
  double bondRadiusRatio = 1.0;  // lambda_b: the bond's radius a = lambda_b R_min (clayBondRadiusRatio)
};

// Radius-independent coefficients of a type pair, computed once per run.
struct PairCoefficients {
  double stiffnessModulus = 0.0; // E_ab (1+a)/(b(1+nu)+g(1-a nu)), Pa: kn = this * A_int / D_eq
  double wallStiffnessModulus = 0.0; // the same with the series modulus E_a E_b/(E_a+E_b), Pa
  double shearRatio = 0.0;       // ks/kn of eq. 4, -
  double sqrtShearRatio = 0.0;   // sqrt(ks/kn), so eta_s = eta_n sqrt(ks/kn) (eq. 5)
  double dampingRatio = 0.0;     // beta of eq. 5
  double friction = 0.0;         // mu
  double cohesionStress = 0.0;   // c (tan phi_mu)^k4 / k3, Pa (eq. 6)
  double elasticLimit = 0.0;     // eps_e
  double plasticStiffnessRatio = 0.0;
  double breakageLimit = 0.0; // eps_b
  bool brittleBond = false;   // a sliding contact loses its bond for good
  bool frictionOnNetForce = false;  // mu acts on max(0, F_rep - F_coh), not on F_rep
  double bondShearRatio = 1.0;      // r of S = mu F_fric + r F_coh (1: the paper's, and brittle)
  bool breaksInShear = false;       // S exceeded breaks the bond (brittle, or clayBondShearRatio)
  double cohesionStrainLimit = 1.0; // eps_c
  bool bondGrowth = true;           // delta_max (and so F_coh) grows, new bonds form: the paper's law
  double bondTensileStrength = 0.0; // sigma_t, Pa (0: the paper's law, F_coh = kc delta_max)
  double bondBendingRatio = 0.0;    // r_b (0: bonds do not resist bending)
  double bondRadiusRatio = 1.0;     // lambda_b
};

// Constants of one contact, from the pair coefficients and the geometry.
struct ContactConstants {
  double kn = 0.0;              // normal spring, N/m (eq. 2)
  double ks = 0.0;              // shear spring, N/m (eq. 4)
  double kp = 0.0;              // plastic loading stiffness, N/m
  double kc = 0.0;              // cohesion stiffness dF_coh/d delta, N/m (eq. 6)
  double etaN = 0.0;            // normal damping, N s/m (eq. 5)
  double etaS = 0.0;            // shear damping, N s/m (eq. 5)
  double friction = 0.0;        // mu
  double elasticOverlap = 0.0;  // delta_e = eps_e D_eq, m
  double breakageOverlap = 0.0; // delta_b = eps_b D_eq, m
  double cohesionOverlap = 0.0; // delta_c = eps_c D_eq: F_coh = kc min(delta_max, delta_c), m
  bool bondGrowth = true;       // false: delta_max stays, no bond forms (clayBondGrowth 0)
  double bondFloorForce = 0.0;  // sigma_t A_int: the least attraction of a bond, N
  bool frictionOnNetForce = false;
  double bondShearRatio = 1.0; // r of S = mu F_fric + r F_coh while bonded, -
};

// Bond state of a contact. Stored as a double in the engine's history.
enum BondState { kUnbonded = 0, kBonded = 1, kBroken = 2 };

// What a contact remembers between time steps (normal part).
struct NormalHistory {
  double plasticOverlap = 0.0; // delta_p: overlap at which the elastic repulsion vanishes, m
  double maxOverlap = 0.0;     // delta_max: the largest overlap of this contact so far, m
  double bondState = kUnbonded;
};

// Result of one normal-force evaluation; all forces in N, positive = repulsive.
struct NormalForce {
  double total = 0.0;     // F_n = F_rep - F_coh + F_damp: what acts on the bodies
  double repulsive = 0.0; // elastic-plastic repulsion F_rep >= 0
  double cohesive = 0.0;  // attraction F_coh >= 0 (eq. 6)
  double damping = 0.0;   // eta_n * approach rate (eq. 1)
};

// A contact's life. An engine may keep a pair's stored history while the pair
// stays near, also after the bodies have parted, so the history carries the
// step of the last touch: a contact that did not touch on the previous step
// is a new one (the bodies met for the first time, or parted and met again)
// and starts as a fresh contact: no plastic or maximum overlap, unbonded,
// a relaxed shear spring. A bond once lost is not re-made by touching again.
// The step and the bond state share one stored double: 4 step + state,
// exact up to 2^51 steps.
inline double encodeTouch(long long step, double bondState) {
  return static_cast<double>(4 * step + static_cast<long long>(bondState));
}
inline long long touchStep(double code) { return static_cast<long long>(code) >> 2; }
inline double touchBondState(double code) {
  return static_cast<double>(static_cast<long long>(code) & 3);
}
// The normal history to go on with at step 'step' from the stored one
// (plasticOverlap, maxOverlap, touch code); fresh is set when the contact is new,
// and the caller then also relaxes its shear spring (freshShearSpring).
inline NormalHistory continueOrStart(double plasticOverlap, double maxOverlap, double code,
                                     long long step, bool &fresh) {
  NormalHistory h;
  fresh = touchStep(code) < step - 1;
  if (!fresh) {
    h.plasticOverlap = plasticOverlap;
    h.maxOverlap = maxOverlap;
    h.bondState = touchBondState(code);
  }
  return h;
}
inline void freshShearSpring(double spring[3]) { spring[0] = spring[1] = spring[2] = 0.0; }

// Equivalent Young's modulus of two elastic segments of equal length in series, Pa:
// the E_ab of eq. 2 for two spheres, whose contact spans both (D_eq = R_a + R_b).
inline double equivalentYoungs(double ea, double eb) {
  return 2.0 * ea * eb / (ea + eb);
}

// Modulus of a sphere's segment (length R_a, E_a) in series with the wall's
// segment of the same length (E_b), per unit length R_a: E_a E_b/(E_a + E_b), Pa.
// A rigid wall (E_b -> inf) gives E_a, the sphere's own bar stiffness; a wall
// of the sphere's own modulus gives E_a/2 (docs/contact-model.md, walls).
inline double wallSeriesYoungs(double ea, double eb) {
  return ea * eb / (ea + eb);
}

// Radius-independent coefficients of a pair. Assumes validated parameters
// (checkValue and checkPair in clay_parameters.h).
inline PairCoefficients pairCoefficients(const ClayParameters &p) {
  PairCoefficients c;
  const double e = equivalentYoungs(p.youngsA, p.youngsB);
  const double nu = 0.5 * (p.poissonA + p.poissonB);
  // Eq. 2, with Hentz et al. (2004)'s denominator b(1+nu)+g(1-a nu); the
  // paper prints g(1-a), which does not follow from Hentz's relations.
  const double bracket = (1.0 + p.alphaK) / (p.betaK * (1.0 + nu) + p.gammaK * (1.0 - p.alphaK * nu));
  c.stiffnessModulus = e * bracket;
  c.wallStiffnessModulus = wallSeriesYoungs(p.youngsA, p.youngsB) * bracket;
  c.shearRatio = (1.0 - p.alphaK * nu) / (1.0 + nu); // eq. 4
  c.sqrtShearRatio = std::sqrt(c.shearRatio);
  c.dampingRatio = p.dampingRatio;
  c.friction = p.friction;
  // Eq. 6: c (tan phi_mu)^k4 / k3 multiplies a contact area (see contactConstants).
  c.cohesionStress = p.cohesion * std::pow(p.friction, p.cohesionK4) / p.cohesionK3;
  c.elasticLimit = p.elasticLimit;
  c.plasticStiffnessRatio = p.plasticStiffnessRatio;
  c.breakageLimit = p.breakageLimit;
  c.brittleBond = p.brittleBond != 0.0;
  c.frictionOnNetForce = p.frictionOnNetForce != 0.0;
  // a bond shear strength of its own (r_s > 0) or the brittle bond (r = 1): S exceeded breaks
  c.breaksInShear = c.brittleBond || p.bondShearRatio > 0.0;
  c.bondShearRatio = p.bondShearRatio > 0.0 ? p.bondShearRatio : 1.0;
  c.cohesionStrainLimit = p.cohesionStrainLimit;
  c.bondGrowth = p.bondGrowth != 0.0;
  c.bondTensileStrength = p.bondTensileStrength;
  c.bondBendingRatio = p.bondBendingRatio;
  c.bondRadiusRatio = p.bondRadiusRatio;
  return c;
}

// Contact constants for spheres of radii ra, rb (m), or a sphere of radius ra
// on a flat wall when rb <= 0, with effective mass meff (kg).
//   Sphere-sphere: D_eq = ra + rb, A_int = pi min(ra,rb)^2, R* = ra rb/(ra+rb),
//                  kn = E_ab H A_int/D_eq (eq. 2, H its bracket),
//                  kc = 2 s A_int/D_eq (eq. 6, s = cohesionStress),
//                  F_t = sigma_t A_int (the bond's tensile strength of its own).
//   Sphere-wall:   D_eq = ra,      A_int = pi ra^2,         R* = ra,
//                  kn = H A_int/(ra/E_a + ra/E_b) = E_a E_b/(E_a+E_b) H pi ra:
//                  the sphere's segment in series with the wall's; a rigid
//                  wall gives the sphere's own E_a H pi ra (not 2 E_a H pi ra);
//                  kc = 2 s A_int/D_eq = 2 pi ra s, F_t = sigma_t pi ra^2.
// Called once per contact and step (the hot path): one division, one sqrt.
inline ContactConstants contactConstants(const PairCoefficients &c, double ra, double rb,
                                         double meff) {
  ContactConstants k;
  // Eq. 6 made dimensionally consistent: F_coh = c (tan phi)^k4/k3 * A_c(delta),
  // A_c = 2 A_int delta/D_eq: the bond acts on eq. 2's interaction area at the
  // contact strain delta/D_eq. For equal spheres and on a wall this is the
  // geometric contact area 2 pi R* delta of the overlapping spheres; for
  // unequal ones it keeps kc/kn, and so the stability of plastic loading
  // (kc < kp), independent of the radius ratio (docs/contact-model.md, eq. 6).
  double dEq;
  if (rb <= 0.0) {
    dEq = ra;
    k.kn = c.wallStiffnessModulus * kPi * ra; // pi ra^2 / ra, N/m
    k.kc = 2.0 * kPi * ra * c.cohesionStress;  // 2 (pi ra^2) s / ra, N/m
    k.bondFloorForce = c.bondTensileStrength * kPi * ra * ra; // sigma_t A_int, N
  } else {
    dEq = ra + rb;
    const double inv = 1.0 / dEq;
    const double rMin = ra < rb ? ra : rb;
    const double area = kPi * rMin * rMin;     // A_int, m^2
    const double areaPerLength = area * inv;   // A_int/D_eq, m
    k.kn = c.stiffnessModulus * areaPerLength; // eq. 2, N/m
    k.kc = 2.0 * c.cohesionStress * areaPerLength; // eq. 6, N/m
    k.bondFloorForce = c.bondTensileStrength * area; // sigma_t A_int, N
  }
  k.ks = c.shearRatio * k.kn; // eq. 4, N/m
  k.kp = c.plasticStiffnessRatio * k.kn;
  // Eq. 5 made dimensionally consistent: eta = 2 beta sqrt(m_eff k).
  k.etaN = 2.0 * c.dampingRatio * std::sqrt(meff * k.kn);
  k.etaS = k.etaN * c.sqrtShearRatio;
  k.friction = c.friction;
  k.elasticOverlap = c.elasticLimit * dEq;
  k.breakageOverlap = c.breakageLimit * dEq;
  k.cohesionOverlap = c.cohesionStrainLimit * dEq;
  k.bondGrowth = c.bondGrowth;
  k.frictionOnNetForce = c.frictionOnNetForce;
  k.bondShearRatio = c.bondShearRatio;
  return k;
}

// Time scales of a linear spring-dashpot contact of stiffness kn (N/m),
// effective mass meff (kg) and damping ratio beta, s.
//   contact duration (undamped half period) t_c = pi sqrt(meff/kn);
//   stability limit of the explicit (velocity Verlet) integration,
//   dt_max = 2/omega (sqrt(1 + beta^2) - beta), omega = sqrt(kn/meff).
inline double contactDuration(double kn, double meff) {
  return kPi * std::sqrt(meff / kn);
}
inline double stabilityLimit(double kn, double meff, double beta) {
  return 2.0 * std::sqrt(meff / kn) * (std::sqrt(1.0 + beta * beta) - beta);
}

// Repulsive part of the normal force from the current overlap and the
// permanent overlap of the history, N (the F_rep of normalForce).
inline double repulsiveForce(const ContactConstants &k, double delta, double plasticOverlap) {
  const double elastic = k.kn * (delta - plasticOverlap);
  return elastic > 0.0 ? elastic : 0.0;
}

// The overlap eq. 6 takes for a bond whose contact reached deltaMax, m: deltaMax,
// capped at delta_c = eps_c D_eq (clayCohesionStrainLimit).
inline double bondOverlap(const ContactConstants &k, double deltaMax) {
  return deltaMax < k.cohesionOverlap ? deltaMax : k.cohesionOverlap;
}

// The attraction of a bond whose contact reached deltaMax, N: eq. 6's kc min(delta_max,
// delta_c), and with a tensile strength of its own (clayBondTensileStrength sigma_t > 0) at
// least F_t = sigma_t A_int, whatever load the contact carried. The paper's attraction is
// also the bond's pull-off force, so it bounds a bond's tensile strength by its preload
// (kc < kp < kn); the floor gives a bond that strength without that load, as the constant
// pull-off force of an adhesive contact in Derjaguin, Muller & Toporov (1975)
// (docs/contact-model.md, a bond's tensile strength of its own).
inline double bondCohesion(const ContactConstants &k, double deltaMax) {
  const double grown = k.kc * bondOverlap(k, deltaMax);
  return grown > k.bondFloorForce ? grown : k.bondFloorForce;
}

// Normal force for overlap delta (m) and approach rate deltaDot (m/s, > 0 when
// the bodies approach). Updates the history when updateHistory is true.
//
//   Repulsion (eq. 1 spring, elastic-plastic): F_rep = max(kn (delta - delta_p), 0);
//     loading past delta_e follows the yield line F_y = kn delta_e + kp (delta - delta_e)
//     and leaves the permanent (plastic) overlap delta_p = delta - F_y/kn.
//   Cohesion (eq. 6): the attraction grows with the overlap during compression,
//     F_coh = kc min(delta_max, delta_c), and is kept when the contact unloads
//     (delta_c = eps_c D_eq, clayCohesionStrainLimit, caps what confinement beyond
//     the preparation adds to a bond; eps_c = 1, the default, is never reached; a tensile
//     strength of its own, clayBondTensileStrength, sets a floor F_t = sigma_t A_int under
//     it: bondCohesion): repulsion and attraction then balance at delta_eq = delta_p + F_coh / kn and the
//     contact carries tension below it (a bilateral bond). The bond forms when
//     the overlap first exceeds delta_b and breaks, for good, when it falls
//     below delta_b again (or, with brittle bonds, when the contact slides:
//     bondedShearForce); after that the contact is repulsive only.
//   Bonds that do not grow (an option, clayBondGrowth 0, for a test after its preparation):
//     delta_max stays where it was, so every bond keeps the strength it had, and no new bond
//     forms; the repulsion and its plastic overlap follow the law as before
//     (docs/contact-model.md, bonds formed by the preparation only).
//   Damping (eqs. 1 and 5): F_damp = eta_n deltaDot.
inline NormalForce normalForce(const ContactConstants &k, double delta, double deltaDot,
                               NormalHistory &h, bool updateHistory = true) {
  double deltaP = h.plasticOverlap;
  const double deltaMax = k.bondGrowth && delta > h.maxOverlap ? delta : h.maxOverlap;
  double state = h.bondState;
  if (delta > k.elasticOverlap) {
    const double yieldForce = k.kn * k.elasticOverlap + k.kp * (delta - k.elasticOverlap);
    if (k.kn * (delta - deltaP) > yieldForce)
      deltaP = delta - yieldForce / k.kn; // plastic loading moves the permanent overlap
  }
  if (state == kUnbonded && k.kc > 0.0 && k.bondGrowth && delta > k.breakageOverlap)
    state = kBonded;
  else if (state == kBonded && delta < k.breakageOverlap)
    state = kBroken;

  NormalForce f;
  f.repulsive = repulsiveForce(k, delta, deltaP);
  f.cohesive = state == kBonded ? bondCohesion(k, deltaMax) : 0.0;
  f.damping = k.etaN * deltaDot;
  f.total = f.repulsive - f.cohesive + f.damping;
  if (updateHistory) {
    h.plasticOverlap = deltaP;
    h.maxOverlap = deltaMax;
    h.bondState = state;
  }
  return f;
}

// The normal force Coulomb friction acts on, N: the repulsion F_rep (the paper's
// law), or with clayFrictionOnNetForce 1 the net compression max(0, F_rep - F_coh):
// a bonded contact at rest (F_rep = F_coh) then has no friction, and its shear
// strength is its cohesive term alone (as yade's CohFrictPhys on the net force).
inline double frictionNormalForce(const ContactConstants &k, const NormalForce &f) {
  if (!k.frictionOnNetForce)
    return f.repulsive;
  const double net = f.repulsive - f.cohesive;
  return net > 0.0 ? net : 0.0;
}

// Mohr-Coulomb strength of the contact in shear, N: S = mu F_fric + r F_coh, friction on
// the force above plus r times the cohesive term (c A_c(delta_max) (tan phi)^k4/k3 =
// F_coh) while bonded; r = 1 in the paper's law, r = r_s (clayBondShearRatio) for a bond
// with a shear strength of its own: the bond's envelope has the intercept r_s F_coh,
// proportional to the bond's tensile strength F_coh, as a parallel bond's.
inline double shearStrength(const ContactConstants &k, const NormalForce &f) {
  return k.friction * frictionNormalForce(k, f) + k.bondShearRatio * f.cohesive;
}

// Incremental shear spring with damping and sliding (eq. 3 and Coulomb).
//   spring: accumulated tangential displacement (m), history, in/out
//   en: unit normal; vt: tangential relative velocity (m/s); dt: time step (s)
//   force: tangential force on body a (N), out. Returns true when sliding.
inline bool shearForce(const ContactConstants &k, double strength, const double en[3],
                       const double vt[3], double dt, bool updateHistory, double spring[3],
                       double force[3]) {
  // scalars, not a local array: the array form compiled to partial vector
  // loads of stack copies that stalled on store forwarding (bench/README.md)
  double sx = spring[0], sy = spring[1], sz = spring[2];
  if (updateHistory) {
    sx += vt[0] * dt;
    sy += vt[1] * dt;
    sz += vt[2] * dt;
    // keep the spring in the current tangent plane (the contact rotates)
    const double sn = sx * en[0] + sy * en[1] + sz * en[2];
    sx -= sn * en[0];
    sy -= sn * en[1];
    sz -= sn * en[2];
  }
  const double mag2 = sx * sx + sy * sy + sz * sz;
  // |ks s| > strength, compared squared (strength >= 0): no sqrt while sticking
  const bool sliding = k.ks * k.ks * mag2 > strength * strength;
  if (sliding) {
    // sliding: the spring is cut back to the strength, no viscous part
    const double ratio = strength / (k.ks * std::sqrt(mag2));
    sx *= ratio;
    sy *= ratio;
    sz *= ratio;
    force[0] = -k.ks * sx;
    force[1] = -k.ks * sy;
    force[2] = -k.ks * sz;
  } else {
    force[0] = -k.ks * sx - k.etaS * vt[0];
    force[1] = -k.ks * sy - k.etaS * vt[1];
    force[2] = -k.ks * sz - k.etaS * vt[2];
  }
  if (updateHistory) {
    spring[0] = sx;
    spring[1] = sy;
    spring[2] = sz;
  }
  return sliding;
}

// Shear of one step with the bond rule of the pair (breaks: a bonded contact
// that slides breaks for good). Without brittle bonds this is shearForce with
// the Mohr-Coulomb strength S = mu F_rep + F_coh, the paper's law: the bond's
// cohesion stays in S while the contact slides (ductile in shear). With
// brittle bonds (an option, clayBrittleBond 1, as yade's 'fragile' cohesive
// contacts), a bonded contact whose spring would exceed S breaks in that step:
// h.bondState becomes kBroken, the spring is cut back to the friction alone,
// S = mu F_rep, and the normal attraction is gone from the next step on (the
// normal force of this step was evaluated before the shear). A bond shear
// strength of its own (clayBondShearRatio r_s > 0) follows the same rule with
// S = mu F_fric + r_s F_coh, the bond's Mohr-Coulomb envelope; the brittle bond
// is r_s = 1. After the break F_coh = 0, so F_fric = F_rep under either friction
// rule. Returns true when sliding; h changes only when updateHistory is true.
inline bool bondedShearForce(const ContactConstants &k, const NormalForce &f, bool breaks,
                             NormalHistory &h, const double en[3], const double vt[3], double dt,
                             bool updateHistory, double spring[3], double force[3]) {
  const double strength = shearStrength(k, f);
  const bool sliding = shearForce(k, strength, en, vt, dt, updateHistory, spring, force);
  if (!sliding || !breaks || h.bondState != kBonded || !(f.cohesive > 0.0))
    return sliding;
  // sliding force is -ks * spring cut to S/ks: cut it further to mu F_rep
  // (strength > 0: it holds the cohesive term r F_coh > 0)
  const double ratio = k.friction * f.repulsive / strength;
  for (int d = 0; d < 3; ++d)
    force[d] *= ratio;
  if (updateHistory) {
    for (int d = 0; d < 3; ++d)
      spring[d] *= ratio;
    h.bondState = kBroken;
  }
  return sliding;
}

// Loading on the yield line, a bonded contact's force grows as (kp - kc) per
// unit overlap (eqs. 1 and 6): stable only while kc < kp; at kc >= kp the
// attraction outgrows the plastic repulsion and the contact collapses into
// itself. With A_c = 2 A_int delta/D_eq, kc/kp = 2 s/(lp S) for every pair of
// spheres whatever their radii (s = cohesionStress, S = stiffnessModulus,
// lp = plasticStiffnessRatio), 2 s/(lp S_wall) on a wall: the parameter check
// of the pair (checkPair) covers every contact it can make.
inline double cohesionToPlasticStiffness(const PairCoefficients &c, bool wall) {
  return 2.0 * c.cohesionStress /
         ((wall ? c.wallStiffnessModulus : c.stiffnessModulus) * c.plasticStiffnessRatio);
}

// Overlap at which repulsion and attraction of a bonded contact balance, m.
inline double equilibriumOverlap(const ContactConstants &k, const NormalHistory &h) {
  return h.plasticOverlap + bondCohesion(k, h.maxOverlap) / k.kn;
}

// Coefficient of restitution of the linear spring-dashpot with damping ratio beta.
inline double restitutionCoefficient(double beta) {
  return std::exp(-kPi * beta / std::sqrt(1.0 - beta * beta));
}

} // namespace clay

#endif
