// Tier 1: the pure clay law against analytic values (docs/contact-model.md).
#include "clay_law.h"
#include "clay_parameters.h"
#include "clay_test_soils.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace clay;

namespace {

ClayParameters soil() { return clay_test::elasticSoil(); }

// Drives the law along a list of overlaps (quasi-static: deltaDot = 0).
NormalForce at(const ContactConstants &k, NormalHistory &h, double delta) {
  return normalForce(k, delta, 0.0, h);
}

} // namespace

TEST(Stiffness, Eq2WithHentzDenominator) {
  ClayParameters p = soil();
  p.alphaK = 2.0;
  p.betaK = 1.5;
  p.gammaK = 0.8;
  const PairCoefficients c = pairCoefficients(p);
  const double r = 0.004;
  const ContactConstants k = contactConstants(c, r, r, 1e-3);
  // kn = E A/D (1+a)/(b(1+nu)+g(1-a nu)), A = pi r^2, D = 2r
  const double expected = 50e6 * M_PI * r * r / (2 * r) * 3.0 / (1.5 * 1.3 + 0.8 * (1 - 0.6));
  EXPECT_NEAR(k.kn, expected, 1e-9 * expected);
  // the paper's printed denominator b(1+nu)+g(1-a) would give a different value
  const double printed = 50e6 * M_PI * r * r / (2 * r) * 3.0 / (1.5 * 1.3 + 0.8 * (1 - 2.0));
  EXPECT_GT(std::fabs(k.kn - printed), 0.1 * expected);
}

TEST(Stiffness, DefaultFitParametersGiveBarStiffness) {
  const ContactConstants k = contactConstants(pairCoefficients(soil()), 0.005, 0.005, 1e-3);
  EXPECT_NEAR(k.kn, 50e6 * M_PI * 0.005 * 0.005 / 0.01, 1e-6);
}

TEST(Stiffness, Eq4ShearRatio) {
  ClayParameters p = soil();
  p.alphaK = 2.0;
  const ContactConstants k = contactConstants(pairCoefficients(p), 0.003, 0.005, 1e-3);
  EXPECT_NEAR(k.ks / k.kn, (1 - 2.0 * 0.3) / 1.3, 1e-12);
}

TEST(Stiffness, UnequalSpheres) {
  const PairCoefficients c = pairCoefficients(soil());
  const ContactConstants pair = contactConstants(c, 0.002, 0.006, 1e-3);
  EXPECT_NEAR(pair.kn, 50e6 * M_PI * 0.002 * 0.002 / 0.008, 1e-6);
  EXPECT_NEAR(pair.elasticOverlap, 0.5 * 0.008, 1e-15);
}

// A sphere on a wall: its segment (length R, E_a) in series with the wall's
// (length R, E_b), k = pi R^2 / (R/E_a + R/E_b).
TEST(StiffnessWall, RigidWallIsTheSpheresOwnBarStiffness) {
  ClayParameters p = soil();
  p.youngsB = 2e11; // steel
  const double r = 0.005;
  const ContactConstants k = contactConstants(pairCoefficients(p), r, 0.0, 1e-3);
  const double series = M_PI * r * r / (r / 50e6 + r / 2e11);
  EXPECT_NEAR(k.kn, series, 1e-9 * series);
  // the rigid limit E_b -> inf is E_a pi R, half of what E_ab = 2 E_a E_b/(E_a+E_b)
  // with D_eq = R would give
  p.youngsB = 1e30;
  const ContactConstants rigid = contactConstants(pairCoefficients(p), r, 0.0, 1e-3);
  EXPECT_NEAR(rigid.kn, 50e6 * M_PI * r, 1e-9 * 50e6 * M_PI * r);
  EXPECT_LT(rigid.kn, 0.51 * equivalentYoungs(50e6, 1e30) * M_PI * r);
  EXPECT_NEAR(rigid.elasticOverlap, 0.5 * r, 1e-15); // D_eq = R: the sphere's strain
}

TEST(StiffnessWall, SoftWallOfTheSpheresModulusIsTheEqualSpherePair) {
  // the same overlap into a wall of the sphere's own material and into an
  // equal sphere gives the same force: each body takes half the overlap
  const PairCoefficients c = pairCoefficients(soil());
  const double r = 0.004;
  const ContactConstants wall = contactConstants(c, r, 0.0, 1e-3);
  const ContactConstants pair = contactConstants(c, r, r, 1e-3);
  EXPECT_NEAR(wall.kn, pair.kn, 1e-12 * pair.kn);
  EXPECT_NEAR(wall.kn, 0.5 * 50e6 * M_PI * r, 1e-9 * wall.kn);
}

TEST(StiffnessWall, DeformableWallLengthensTheContact) {
  // a sphere of 5 mm, E 10 MPa, dropped undamped: on a rigid wall it touches
  // for pi sqrt(m/(E pi R)); on a wall of its own modulus sqrt(2) longer
  ClayParameters p = soil();
  p.youngsA = 10e6;
  const double r = 0.005, m = 2000 * 4.0 / 3.0 * M_PI * r * r * r;
  p.youngsB = 1e30;
  const double tRigid = contactDuration(contactConstants(pairCoefficients(p), r, 0.0, m).kn, m);
  EXPECT_NEAR(tRigid, M_PI * std::sqrt(m / (10e6 * M_PI * r)), 1e-9 * tRigid);
  p.youngsB = 10e6;
  const double tSoft = contactDuration(contactConstants(pairCoefficients(p), r, 0.0, m).kn, m);
  EXPECT_NEAR(tSoft / tRigid, std::sqrt(2.0), 1e-9);
}

TEST(TimeStep, ContactDurationAndStabilityLimit) {
  const double kn = 4e5, m = 1e-3;
  const double omega = std::sqrt(kn / m);
  EXPECT_NEAR(contactDuration(kn, m), M_PI / omega, 1e-15);
  EXPECT_NEAR(stabilityLimit(kn, m, 0.0), 2.0 / omega, 1e-15);
  // damping lowers the limit: 2/omega (sqrt(1+b^2) - b)
  EXPECT_NEAR(stabilityLimit(kn, m, 0.3), 2.0 / omega * (std::sqrt(1.09) - 0.3), 1e-15);
  EXPECT_LT(stabilityLimit(kn, m, 0.3), stabilityLimit(kn, m, 0.0));
}

TEST(Stiffness, HarmonicEquivalentModulus) {
  ClayParameters p = soil();
  p.youngsA = 20e6;
  p.youngsB = 60e6;
  const PairCoefficients c = pairCoefficients(p);
  EXPECT_NEAR(c.stiffnessModulus, 30e6, 1e-3); // 2 E_a E_b/(E_a+E_b)
}

TEST(Damping, Eq5DimensionallyConsistent) {
  ClayParameters p = soil();
  p.dampingRatio = 0.3;
  const double meff = 2e-4;
  const ContactConstants k = contactConstants(pairCoefficients(p), 0.004, 0.004, meff);
  EXPECT_NEAR(k.etaN, 2 * 0.3 * std::sqrt(meff * k.kn), 1e-12);
  EXPECT_NEAR(k.etaS, 2 * 0.3 * std::sqrt(meff * k.ks), 1e-12);
  NormalHistory h;
  const NormalForce f = normalForce(k, 1e-6, 0.2, h);
  EXPECT_NEAR(f.damping, k.etaN * 0.2, 1e-12);
  EXPECT_NEAR(f.total, k.kn * 1e-6 + k.etaN * 0.2, 1e-9);
}

TEST(Damping, RestitutionOfLinearSpringDashpot) {
  // integrate a head-on collision with the law and compare with exp(-pi b/sqrt(1-b^2))
  for (double beta : {0.05, 0.2, 0.5}) {
    ClayParameters p = soil();
    p.dampingRatio = beta;
    const double meff = 1e-3;
    const ContactConstants k = contactConstants(pairCoefficients(p), 0.005, 0.005, meff);
    NormalHistory h;
    const double v0 = 1.0;
    double delta = 0, rate = v0; // rate = d delta/dt
    const double dt = 2e-3 * std::sqrt(meff / k.kn);
    while (delta >= 0) {
      const NormalForce f = normalForce(k, delta, rate, h);
      rate -= f.total / meff * dt;
      delta += rate * dt;
    }
    EXPECT_NEAR(-rate / v0, restitutionCoefficient(beta), 5e-3) << "beta " << beta;
  }
}

TEST(Normal, ElasticLoadingUnloadingRetraces) {
  const ContactConstants k = contactConstants(pairCoefficients(soil()), 0.005, 0.005, 1e-3);
  NormalHistory h;
  for (double d : {1e-5, 4e-5, 2e-5, 4e-5, 1e-6}) {
    EXPECT_NEAR(at(k, h, d).total, k.kn * d, 1e-9);
    EXPECT_EQ(h.plasticOverlap, 0.0);
  }
}

TEST(Normal, PlasticLoadingLeavesPermanentOverlap) {
  ClayParameters p = soil();
  p.elasticLimit = 0.001; // delta_e = 1e-5 m for D_eq = 0.01 m
  p.plasticStiffnessRatio = 0.25;
  const ContactConstants k = contactConstants(pairCoefficients(p), 0.005, 0.005, 1e-3);
  NormalHistory h;
  const double de = 1e-5;
  EXPECT_NEAR(at(k, h, de).total, k.kn * de, 1e-9); // at the limit: still elastic
  EXPECT_EQ(h.plasticOverlap, 0.0);
  const double d = 3e-5;
  const double fy = k.kn * de + k.kp * (d - de); // yield line
  EXPECT_NEAR(at(k, h, d).total, fy, 1e-9);
  EXPECT_NEAR(h.plasticOverlap, (d - de) * (1 - 0.25), 1e-15);
  // unloading is elastic with kn from the permanent overlap
  const double dp = h.plasticOverlap;
  EXPECT_NEAR(at(k, h, 2e-5).total, k.kn * (2e-5 - dp), 1e-9);
  EXPECT_NEAR(at(k, h, dp * 0.5).total, 0.0, 1e-12); // no cohesion: no tension
  // reloading retraces the unloading line up to the yield line
  EXPECT_NEAR(at(k, h, 2.5e-5).total, k.kn * (2.5e-5 - dp), 1e-9);
  EXPECT_NEAR(h.plasticOverlap, dp, 1e-18);
}

TEST(Normal, ReducesToLinearSpringDashpotWithoutCohesion) {
  ClayParameters p = soil();
  p.dampingRatio = 0.1;
  const ContactConstants k = contactConstants(pairCoefficients(p), 0.005, 0.005, 1e-3);
  NormalHistory h;
  const NormalForce f = normalForce(k, 1e-3, -0.3, h);
  EXPECT_NEAR(f.total, k.kn * 1e-3 - k.etaN * 0.3, 1e-9);
  EXPECT_EQ(f.cohesive, 0.0);
  EXPECT_EQ(h.bondState, kUnbonded);
}

class Cohesive : public ::testing::Test {
protected:
  void SetUp() override {
    p = clay_test::cohesiveSoil(); // delta_b = 5e-7 m
    k = contactConstants(pairCoefficients(p), 0.005, 0.005, 1e-3);
  }
  ClayParameters p;
  ContactConstants k;
};

TEST_F(Cohesive, Eq6ConsistentForm) {
  // F_coh = c (tan phi)^k4 / k3 * A_c, A_c = 2 A_int delta/D_eq: for equal
  // spheres the contact area 2 pi R* delta; R* = 2.5 mm
  const double kc = 100e3 * 0.5 / 0.01 * 2 * M_PI * 0.0025;
  EXPECT_NEAR(k.kc, kc, 1e-9 * kc);
  // unequal spheres 2 and 8 mm: A_int/D_eq = pi (2 mm)^2 / 10 mm
  const ContactConstants u = contactConstants(pairCoefficients(p), 0.002, 0.008, 1e-3);
  const double kcu = 100e3 * 0.5 / 0.01 * 2 * M_PI * 0.002 * 0.002 / 0.010;
  EXPECT_NEAR(u.kc, kcu, 1e-9 * kcu);
  // on a wall: A_int/D_eq = pi ra
  const ContactConstants w = contactConstants(pairCoefficients(p), 0.005, 0.0, 1e-3);
  EXPECT_NEAR(w.kc, 100e3 * 0.5 / 0.01 * 2 * M_PI * 0.005, 1e-6);
  NormalHistory h;
  const NormalForce f = at(k, h, 5e-6);
  EXPECT_NEAR(f.cohesive, kc * 5e-6, 1e-12);
  EXPECT_NEAR(f.total, (k.kn - kc) * 5e-6, 1e-9);
}

TEST_F(Cohesive, CohesionGrowsWithOverlap) {
  NormalHistory h;
  double last = 0;
  for (double d : {1e-6, 5e-6, 1e-5, 2e-5, 4e-5}) { // loading: F_coh = kc delta
    const double c = at(k, h, d).cohesive;
    EXPECT_GT(c, last);
    last = c;
  }
}

TEST_F(Cohesive, BondFormsOnCompressionAndCarriesTension) {
  NormalHistory h;
  at(k, h, 3e-7);
  EXPECT_EQ(h.bondState, kUnbonded); // below delta_b = 5e-7 m: no bond yet
  const double dmax = 0.5e-5;        // elastic: the bond needs no plasticity
  at(k, h, dmax);
  EXPECT_EQ(h.bondState, kBonded);
  EXPECT_EQ(h.plasticOverlap, 0.0);
  // the attraction stays at kc delta_max on unloading: equilibrium and tension
  const double deq = equilibriumOverlap(k, h);
  EXPECT_NEAR(deq, k.kc * dmax / k.kn, 1e-18);
  EXPECT_NEAR(at(k, h, deq).total, 0.0, 1e-9);
  const NormalForce t = at(k, h, 0.6 * deq);
  EXPECT_NEAR(t.total, k.kn * 0.6 * deq - k.kc * dmax, 1e-9);
  EXPECT_LT(t.total, 0.0);
  EXPECT_EQ(h.bondState, kBonded);
}

TEST_F(Cohesive, PlasticContactBondsAtItsPermanentOverlap) {
  NormalHistory h;
  at(k, h, 4e-5);
  const double dp = h.plasticOverlap;
  ASSERT_GT(dp, 0.0);
  const double deq = equilibriumOverlap(k, h);
  EXPECT_NEAR(deq, dp + k.kc * 4e-5 / k.kn, 1e-15);
  EXPECT_NEAR(at(k, h, deq).total, 0.0, 1e-9);
  // below delta_p the repulsion is gone and the full attraction pulls
  EXPECT_NEAR(at(k, h, 0.5 * dp).total, -k.kc * 4e-5, 1e-12);
}

TEST_F(Cohesive, BreakageIsIrreversible) {
  NormalHistory h;
  at(k, h, 4e-5);
  const double dp = h.plasticOverlap;
  const double db = k.breakageOverlap; // 0.00005 * 0.01 m
  EXPECT_LT(at(k, h, db * 1.01).total, 0.0);
  EXPECT_EQ(h.bondState, kBonded);
  const NormalForce broken = at(k, h, db * 0.99);
  EXPECT_EQ(h.bondState, kBroken);
  EXPECT_EQ(broken.total, 0.0); // repulsive only, and below delta_p: nothing
  // re-compressed, even past the elastic limit: repulsion and friction only
  const NormalForce again = at(k, h, 6e-5);
  EXPECT_EQ(h.bondState, kBroken);
  EXPECT_EQ(again.cohesive, 0.0);
  EXPECT_GT(again.total, 0.0);
  EXPECT_GT(h.plasticOverlap, dp);
  EXPECT_NEAR(shearStrength(k, again), k.friction * again.repulsive, 1e-12);
}

TEST_F(Cohesive, ShearStrengthIsMohrCoulomb) {
  NormalHistory h;
  const NormalForce f = at(k, h, 4e-5);
  EXPECT_NEAR(shearStrength(k, f), 0.5 * f.repulsive + f.cohesive, 1e-12);
  // at equilibrium the net normal force is zero, the bond still resists shear
  const NormalForce e = at(k, h, equilibriumOverlap(k, h));
  EXPECT_NEAR(e.total, 0.0, 1e-9);
  EXPECT_NEAR(shearStrength(k, e), 0.5 * e.repulsive + k.kc * 4e-5, 1e-12);
}

// Brittle bonds (clayBrittleBond): a bonded contact that slides breaks for good.
class Brittle : public Cohesive {
protected:
  // press the contact past its elastic limit (bonded, plastic), then shear it
  // at constant normal overlap until it slides; returns the step that slid
  int shearUntilSliding(bool brittle, NormalHistory &h, NormalForce &f, double force[3]) {
    const double en[3] = {1, 0, 0};
    const double vt[3] = {0, 1e-3, 0};
    spring[0] = spring[1] = spring[2] = 0.0;
    at(k, h, 4e-5);
    for (int i = 0; i < 100000; ++i) {
      f = at(k, h, 4e-5);
      if (bondedShearForce(k, f, brittle, h, en, vt, 1e-6, true, spring, force))
        return i;
    }
    return -1;
  }
  double spring[3] = {0, 0, 0};
};

TEST_F(Brittle, PaperLawKeepsTheCohesionWhileSliding) {
  NormalHistory h;
  NormalForce f;
  double force[3];
  ASSERT_GT(shearUntilSliding(false, h, f, force), 0);
  EXPECT_EQ(h.bondState, kBonded);
  const double s = k.friction * f.repulsive + f.cohesive; // Mohr-Coulomb with cohesion
  EXPECT_NEAR(std::fabs(force[1]), s, 1e-9 * s);
  EXPECT_GT(f.cohesive, 0.0);
  EXPECT_GT(at(k, h, 4e-5).cohesive, 0.0); // still bonded on the next step
}

TEST_F(Brittle, SlidingBreaksTheBondForGood) {
  NormalHistory h;
  NormalForce f;
  double force[3];
  NormalHistory ductile;
  NormalForce fd;
  double forceDuctile[3];
  const int stepDuctile = shearUntilSliding(false, ductile, fd, forceDuctile);
  const int stepBrittle = shearUntilSliding(true, h, f, force); // leaves its spring
  // it sticks exactly as long as the ductile bond: same strength until then
  EXPECT_EQ(stepBrittle, stepDuctile);
  EXPECT_EQ(h.bondState, kBroken);
  // in the step that slid the spring is cut back to friction alone
  EXPECT_NEAR(std::fabs(force[1]), k.friction * f.repulsive, 1e-9 * f.repulsive);
  EXPECT_NEAR(k.ks * std::fabs(spring[1]), k.friction * f.repulsive, 1e-9 * f.repulsive);
  // from the next step on: no attraction, friction-only strength, whatever the overlap
  const NormalForce next = at(k, h, 4e-5);
  EXPECT_EQ(next.cohesive, 0.0);
  EXPECT_NEAR(next.total, next.repulsive, 1e-12);
  const NormalForce harder = at(k, h, 8e-5);
  EXPECT_EQ(h.bondState, kBroken);
  EXPECT_EQ(harder.cohesive, 0.0);
  EXPECT_NEAR(shearStrength(k, harder), k.friction * harder.repulsive, 1e-12);
}

TEST_F(Brittle, StickingBondIsUntouched) {
  NormalHistory h;
  at(k, h, 4e-5);
  const NormalForce f = at(k, h, 4e-5);
  const double en[3] = {1, 0, 0}, vt[3] = {0, 1e-3, 0};
  double sp[3] = {0, 0, 0}, fb[3], fs[3], sp2[3] = {0, 0, 0};
  NormalHistory h2 = h;
  EXPECT_FALSE(bondedShearForce(k, f, true, h, en, vt, 1e-6, true, sp, fb));
  EXPECT_FALSE(shearForce(k, shearStrength(k, f), en, vt, 1e-6, true, sp2, fs));
  EXPECT_EQ(h.bondState, kBonded);
  EXPECT_EQ(fb[1], fs[1]);
  // without a history update nothing changes, even when it would slide
  double big[3] = {0, 1.0, 0}, fo[3];
  EXPECT_TRUE(bondedShearForce(k, f, true, h2, en, vt, 1e-6, false, big, fo));
  EXPECT_EQ(h2.bondState, kBonded);
  EXPECT_EQ(big[1], 1.0);
  EXPECT_NEAR(std::fabs(fo[1]), k.friction * f.repulsive, 1e-9 * f.repulsive);
}

// The shear options (docs/contact-model.md, shear options), each off by default.
class ShearOptions : public Brittle {
protected:
  ContactConstants with(const ClayParameters &q) const {
    return contactConstants(pairCoefficients(q), 0.005, 0.005, 1e-3);
  }
  // a bonded contact pressed past its elastic limit, unloaded to its equilibrium
  // overlap (zero net normal force), then sheared there at constant overlap
  // until it slides; returns the step that slid (-1: never)
  int shearAtZeroNetLoad(const ContactConstants &kk, bool breaks, NormalHistory &h, NormalForce &f,
                         double force[3]) {
    const double en[3] = {1, 0, 0};
    const double vt[3] = {0, 1e-3, 0};
    spring[0] = spring[1] = spring[2] = 0.0;
    normalForce(kk, 4e-5, 0.0, h);
    const double deq = equilibriumOverlap(kk, h);
    for (int i = 0; i < 200000; ++i) {
      f = normalForce(kk, deq, 0.0, h);
      if (bondedShearForce(kk, f, breaks, h, en, vt, 1e-6, true, spring, force))
        return i;
    }
    return -1;
  }
};

TEST_F(ShearOptions, DefaultsAreThePapersLaw) {
  const ContactConstants d = with(p);
  EXPECT_FALSE(d.frictionOnNetForce);
  EXPECT_EQ(d.bondShearRatio, 1.0);
  EXPECT_FALSE(pairCoefficients(p).breaksInShear);
  NormalHistory h;
  const NormalForce f = at(d, h, 4e-5);
  EXPECT_EQ(f.cohesive, d.kc * 4e-5); // the cap eps_c = 1 is never reached
  EXPECT_EQ(shearStrength(d, f), d.friction * f.repulsive + f.cohesive);
}

TEST_F(ShearOptions, FrictionOnTheNetCompression) {
  ClayParameters q = p;
  q.frictionOnNetForce = 1.0;
  const ContactConstants n = with(q);
  NormalHistory h;
  const NormalForce pressed = at(n, h, 4e-5); // F_rep > F_coh
  ASSERT_GT(pressed.repulsive, pressed.cohesive);
  EXPECT_NEAR(shearStrength(n, pressed),
              n.friction * (pressed.repulsive - pressed.cohesive) + pressed.cohesive,
              1e-12 * pressed.repulsive);
  // at equilibrium (zero net load) there is no friction: S = F_coh alone, where the
  // paper's law gives mu F_rep + F_coh = (1 + mu) F_coh
  const NormalForce e = at(n, h, equilibriumOverlap(n, h));
  EXPECT_NEAR(shearStrength(n, e), e.cohesive, 1e-9 * e.cohesive);
  EXPECT_NEAR(shearStrength(k, e), k.friction * e.repulsive + e.cohesive, 1e-9 * e.cohesive);
  // in tension F_rep < F_coh: still no friction, S = F_coh
  const NormalForce t = at(n, h, 0.5 * equilibriumOverlap(n, h));
  ASSERT_LT(t.total, 0.0);
  EXPECT_EQ(shearStrength(n, t), t.cohesive);
  // unbonded, the net compression is the repulsion: the same friction as the paper's
  NormalHistory u;
  u.bondState = kBroken;
  const NormalForce r = at(n, u, 4e-5);
  EXPECT_EQ(shearStrength(n, r), n.friction * r.repulsive);
}

TEST_F(ShearOptions, BondShearedAtZeroNetLoadBreaksAtItsShearStrength) {
  ClayParameters q = p;
  q.bondShearRatio = 0.3;
  q.frictionOnNetForce = 1.0;
  ASSERT_TRUE(pairCoefficients(q).breaksInShear);
  const ContactConstants b = with(q);
  NormalHistory h;
  NormalForce f;
  double force[3];
  const int step = shearAtZeroNetLoad(b, true, h, f, force);
  ASSERT_GT(step, 0);
  // at zero net load the bond's envelope is its intercept r_s F_coh: the spring's
  // force on the step before the break is below it, within one step's increment
  const double strength = 0.3 * f.cohesive;
  const double increment = b.ks * 1e-3 * 1e-6;
  EXPECT_NEAR(step * increment, strength, 1.5 * increment);
  EXPECT_EQ(h.bondState, kBroken);
  // it slides on friction alone after the break: mu F_rep, the bond gone for good
  EXPECT_NEAR(std::fabs(force[1]), b.friction * f.repulsive, 1e-9 * f.repulsive);
  const NormalForce next = at(b, h, 8e-5);
  EXPECT_EQ(next.cohesive, 0.0);
  EXPECT_EQ(h.bondState, kBroken);
  // the paper's bond at the same load slides at mu F_rep + F_coh and keeps its bond
  NormalHistory hd;
  NormalForce fd;
  double fdu[3];
  const int stepDuctile = shearAtZeroNetLoad(k, false, hd, fd, fdu);
  EXPECT_GT(stepDuctile, step);
  EXPECT_EQ(hd.bondState, kBonded);
  EXPECT_NEAR(std::fabs(fdu[1]), k.friction * fd.repulsive + fd.cohesive, 1e-9 * fd.cohesive);
}

TEST_F(ShearOptions, BondShearRatioOneIsTheBrittleBond) {
  // the two parameter sets map to the same rule: both break in shear, both at S = mu F_rep + F_coh
  ClayParameters brittle = p, ratio = p, stronger = p;
  brittle.brittleBond = 1.0;
  ratio.bondShearRatio = 1.0;
  stronger.bondShearRatio = 2.0;
  const PairCoefficients cb = pairCoefficients(brittle), cr = pairCoefficients(ratio);
  EXPECT_TRUE(cb.breaksInShear);
  EXPECT_TRUE(cr.breaksInShear);
  EXPECT_EQ(cb.bondShearRatio, cr.bondShearRatio);
  NormalHistory hb, hr, hs;
  NormalForce fb, fr, fs;
  double forceB[3], forceR[3], forceS[3];
  k = with(brittle);
  const int stepBrittle = shearUntilSliding(cb.breaksInShear, hb, fb, forceB);
  k = with(ratio);
  const int stepRatio = shearUntilSliding(cr.breaksInShear, hr, fr, forceR);
  EXPECT_EQ(stepRatio, stepBrittle);
  EXPECT_EQ(hr.bondState, kBroken);
  EXPECT_EQ(forceR[1], forceB[1]);
  // a bond twice as strong in shear holds longer, by its extra F_coh of spring travel
  k = with(stronger);
  const int stepStronger = shearUntilSliding(true, hs, fs, forceS);
  EXPECT_EQ(hs.bondState, kBroken);
  const double increment = k.ks * 1e-3 * 1e-6; // spring force added per step
  EXPECT_NEAR((stepStronger - stepBrittle) * increment, fs.cohesive, 2.0 * increment);
}

TEST_F(ShearOptions, CohesionStopsGrowingAtItsStrainLimit) {
  ClayParameters q = p;
  q.cohesionStrainLimit = 0.002; // delta_c = 2e-5 m on D_eq = 10 mm
  const ContactConstants c = with(q);
  EXPECT_NEAR(c.cohesionOverlap, 2e-5, 1e-18);
  NormalHistory h;
  EXPECT_EQ(at(c, h, 1e-5).cohesive, c.kc * 1e-5); // below the cap: eq. 6 as before
  EXPECT_EQ(at(c, h, 4e-5).cohesive, c.kc * 2e-5); // beyond it: held at kc delta_c
  EXPECT_EQ(at(c, h, 8e-5).cohesive, c.kc * 2e-5);
  EXPECT_EQ(h.maxOverlap, 8e-5);                    // the overlap history itself is kept
  // the repulsion is untouched, so the bonded equilibrium moves inward
  NormalHistory u;
  const NormalForce uncapped = at(k, u, 8e-5);
  EXPECT_EQ(at(c, h, 8e-5).repulsive, uncapped.repulsive);
  const double deq = equilibriumOverlap(c, h);
  EXPECT_NEAR(deq, h.plasticOverlap + c.kc * 2e-5 / c.kn, 1e-18);
  EXPECT_NEAR(at(c, h, deq).total, 0.0, 1e-9);
}

TEST_F(ShearOptions, BondsThatDoNotGrowKeepThePreparationsStrength) {
  // pressed to 4e-5 m with growth (the preparation), then on without it (the test)
  NormalHistory h;
  const NormalForce prepared = at(k, h, 4e-5);
  ClayParameters q = p;
  q.bondGrowth = 0.0;
  const ContactConstants t = with(q);
  EXPECT_FALSE(t.bondGrowth);
  EXPECT_TRUE(with(p).bondGrowth); // the paper's law by default
  // pressed harder: the repulsion yields on as before, the bond stays as it was
  NormalHistory g = h;
  const NormalForce grown = at(k, g, 8e-5);
  const NormalForce kept = at(t, h, 8e-5);
  EXPECT_EQ(h.maxOverlap, 4e-5);
  EXPECT_EQ(kept.cohesive, prepared.cohesive);
  EXPECT_GT(grown.cohesive, 1.9 * prepared.cohesive);
  EXPECT_EQ(kept.repulsive, grown.repulsive);
  EXPECT_EQ(h.plasticOverlap, g.plasticOverlap);
  EXPECT_EQ(h.bondState, kBonded);
  // a contact that starts in the test forms no bond: repulsion only
  NormalHistory fresh;
  const NormalForce f = at(t, fresh, 4e-5);
  EXPECT_EQ(fresh.bondState, kUnbonded);
  EXPECT_EQ(f.cohesive, 0.0);
  EXPECT_EQ(f.total, f.repulsive);
  EXPECT_EQ(checkPair(q, "types 1-1"), "");
  q.bondGrowth = 0.5;
  EXPECT_NE(checkPair(q, "types 1-1").find("clayBondGrowth"), std::string::npos);
}

TEST_F(ShearOptions, BondTensileStrengthIsAFloorUnderEq6) {
  // sigma_t 20 kPa on A_int = pi (5 mm)^2: F_t = 1.5708 N, eq. 6's kc delta_max reaches it at
  // delta_max = 2e-5 m (kc = 78540 N/m)
  ClayParameters q = p;
  q.bondTensileStrength = 20e3;
  const ContactConstants t = with(q);
  const double ft = 20e3 * (M_PI * 0.005 * 0.005); // sigma_t times A_int
  EXPECT_NEAR(t.bondFloorForce, ft, 1e-12 * ft);
  EXPECT_EQ(with(p).bondFloorForce, 0.0); // off by default: the paper's law
  EXPECT_EQ(t.kc, with(p).kc);             // the floor adds no stiffness (kc < kp holds as before)
  // a contact pressed a little past its elastic limit (delta_e 1e-5 m): the floor, not kc delta_max
  NormalHistory h;
  const NormalForce light = at(t, h, 1.5e-5);
  EXPECT_EQ(h.bondState, kBonded);
  ASSERT_GT(h.plasticOverlap, t.breakageOverlap);
  EXPECT_EQ(light.cohesive, ft);
  EXPECT_NEAR(light.total, light.repulsive - ft, 1e-12);
  // pressed beyond the floor's overlap: eq. 6 as printed
  NormalHistory g;
  EXPECT_EQ(at(t, g, 4e-5).cohesive, t.kc * 4e-5);
  // the light contact's pull-off force is F_t: below its plastic overlap the repulsion is gone
  // and the net tension is the floor until the overlap falls below delta_b
  const NormalForce stretched = at(t, h, 0.5 * (h.plasticOverlap + t.breakageOverlap) + 1e-9);
  EXPECT_EQ(stretched.repulsive, 0.0);
  EXPECT_EQ(stretched.total, -ft);
  EXPECT_EQ(h.bondState, kBonded);
  at(t, h, 0.5 * t.breakageOverlap);
  EXPECT_EQ(h.bondState, kBroken);
  EXPECT_EQ(at(t, h, 1e-5).cohesive, 0.0);
  // the bonded equilibrium of a light contact sits at delta_p + F_t / kn
  NormalHistory e;
  at(t, e, 1.5e-5);
  const double deq = equilibriumOverlap(t, e);
  EXPECT_NEAR(deq, e.plasticOverlap + ft / t.kn, 1e-18);
  EXPECT_NEAR(at(t, e, deq).total, 0.0, 1e-12);
  // the shear strength takes the floor as its cohesive term: S = mu F_rep + F_t
  NormalHistory s;
  const NormalForce f = at(t, s, 1.5e-5);
  EXPECT_EQ(shearStrength(t, f), t.friction * f.repulsive + ft);
  // unequal spheres and a wall: A_int = pi R_min^2 and pi R_a^2
  const ContactConstants u = contactConstants(pairCoefficients(q), 0.002, 0.008, 1e-3);
  EXPECT_NEAR(u.bondFloorForce, 20e3 * M_PI * 0.002 * 0.002, 1e-15);
  const ContactConstants w = contactConstants(pairCoefficients(q), 0.005, 0.0, 1e-3);
  EXPECT_NEAR(w.bondFloorForce, ft, 1e-12 * ft);
  // with eps_c at eps_b (0.00005) the floor alone is the bond: a constant pull-off force
  q.cohesionStrainLimit = q.breakageLimit;
  const ContactConstants c = with(q);
  NormalHistory hc;
  EXPECT_EQ(at(c, hc, 4e-5).cohesive, ft);
  EXPECT_EQ(at(c, hc, 8e-5).cohesive, ft);
  // bonds that do not grow keep the floor; an unbonded contact has none
  q = p;
  q.bondTensileStrength = 20e3;
  q.bondGrowth = 0.0;
  const ContactConstants n = with(q);
  NormalHistory kept = h; // broken above
  NormalHistory prepared;
  at(t, prepared, 1.5e-5);
  EXPECT_EQ(at(n, prepared, 3e-5).cohesive, ft);
  NormalHistory fresh;
  EXPECT_EQ(at(n, fresh, 1e-5).cohesive, 0.0);
  EXPECT_EQ(at(n, kept, 1e-5).cohesive, 0.0);
  EXPECT_EQ(checkPair(q, "types 1-1"), "");
  EXPECT_NE(checkValue(*findSpec("clayBondTensileStrength"), -1.0, "types 1-1").find("[0, inf)"),
            std::string::npos);
  EXPECT_EQ(checkValue(*findSpec("clayBondTensileStrength"), 0.0, "types 1-1"), "");
}

TEST(Shear, SpringThenCoulombSliding) {
  const ContactConstants k = contactConstants(pairCoefficients(soil()), 0.005, 0.005, 1e-3);
  const double en[3] = {1, 0, 0};
  const double vt[3] = {0, 1e-3, 0};
  double spring[3] = {0, 0, 0}, f[3];
  const double dt = 1e-5;
  const double strength = 0.5 * 10.0; // mu F_rep with F_rep = 10 N
  bool sliding = shearForce(k, strength, en, vt, dt, true, spring, f);
  EXPECT_FALSE(sliding);
  EXPECT_NEAR(f[1], -k.ks * 1e-8, 1e-12); // eq. 3, no damping (beta 0)
  for (int i = 0; i < 100000 && !sliding; ++i)
    sliding = shearForce(k, strength, en, vt, dt, true, spring, f);
  EXPECT_TRUE(sliding);
  EXPECT_NEAR(std::fabs(f[1]), strength, 1e-9);
  EXPECT_NEAR(k.ks * std::fabs(spring[1]), strength, 1e-9); // spring cut back
}

TEST(Shear, SpringRotatesIntoTangentPlane) {
  const ContactConstants k = contactConstants(pairCoefficients(soil()), 0.005, 0.005, 1e-3);
  const double en[3] = {0, 0, 1};
  const double vt[3] = {0, 0, 0};
  double spring[3] = {1e-6, 0, 1e-6}, f[3];
  shearForce(k, 1e9, en, vt, 1e-5, true, spring, f);
  EXPECT_EQ(spring[2], 0.0);
  EXPECT_NEAR(spring[0], 1e-6, 1e-18);
}

TEST(Symmetry, SwappingBodiesGivesEqualAndOpposite) {
  ClayParameters p = soil();
  p.youngsA = 30e6;
  p.youngsB = 80e6;
  p.poissonA = 0.2;
  p.poissonB = 0.4;
  p.cohesion = 50e3;
  p.cohesionK3 = 0.02;
  p.elasticLimit = 0.002;
  ClayParameters q = p;
  std::swap(q.youngsA, q.youngsB);
  std::swap(q.poissonA, q.poissonB);
  const ContactConstants kab = contactConstants(pairCoefficients(p), 0.003, 0.006, 1e-3);
  const ContactConstants kba = contactConstants(pairCoefficients(q), 0.006, 0.003, 1e-3);
  EXPECT_DOUBLE_EQ(kab.kn, kba.kn);
  EXPECT_DOUBLE_EQ(kab.kc, kba.kc);
  EXPECT_DOUBLE_EQ(kab.etaN, kba.etaN);
  NormalHistory ha, hb;
  for (double d : {1e-5, 5e-5, 2e-5, 1e-5}) {
    EXPECT_DOUBLE_EQ(at(kab, ha, d).total, at(kba, hb, d).total);
  }
  // shear: the spring of b on a is minus that of a on b
  const double en[3] = {1, 0, 0}, enB[3] = {-1, 0, 0};
  const double vt[3] = {0, 2e-3, 1e-3}, vtB[3] = {0, -2e-3, -1e-3};
  double sa[3] = {0, 0, 0}, sb[3] = {0, 0, 0}, fa[3], fb[3];
  for (int i = 0; i < 10; ++i) {
    shearForce(kab, 1.0, en, vt, 1e-5, true, sa, fa);
    shearForce(kba, 1.0, enB, vtB, 1e-5, true, sb, fb);
  }
  for (int d = 0; d < 3; ++d)
    EXPECT_DOUBLE_EQ(fa[d], -fb[d]);
}

// --- a contact's life: the touch code, and a contact that parted is new
TEST(ContactLife, TouchCodeKeepsStepAndBondState) {
  for (long long step : {0LL, 1LL, 123456789LL, (1LL << 49) + 7}) // exact up to 2^51 steps
    for (double state : {double(kUnbonded), double(kBonded), double(kBroken)}) {
      const double code = encodeTouch(step, state);
      EXPECT_EQ(touchStep(code), step);
      EXPECT_EQ(touchBondState(code), state);
    }
}

TEST(ContactLife, TouchingOnThePreviousStepContinues) {
  bool fresh = true;
  const NormalHistory h = continueOrStart(1e-6, 3e-6, encodeTouch(99, kBonded), 100, fresh);
  EXPECT_FALSE(fresh);
  EXPECT_EQ(h.plasticOverlap, 1e-6);
  EXPECT_EQ(h.maxOverlap, 3e-6);
  EXPECT_EQ(h.bondState, kBonded);
}

TEST(ContactLife, AContactThatPartedStartsFreshAndUnbonded) {
  // last touch two steps ago: the bodies parted for a step; a broken bond
  // and a bonded one alike come back as a new, unbonded contact
  for (double state : {double(kBonded), double(kBroken)}) {
    bool fresh = false;
    const NormalHistory h = continueOrStart(1e-6, 3e-6, encodeTouch(98, state), 100, fresh);
    EXPECT_TRUE(fresh);
    EXPECT_EQ(h.plasticOverlap, 0.0);
    EXPECT_EQ(h.maxOverlap, 0.0);
    EXPECT_EQ(h.bondState, kUnbonded);
  }
  // a pair the engine has just created (history all zero) at step 5 is new too
  bool fresh = false;
  continueOrStart(0.0, 0.0, 0.0, 5, fresh);
  EXPECT_TRUE(fresh);
  double spring[3] = {1e-6, -2e-6, 3e-6};
  freshShearSpring(spring);
  EXPECT_EQ(spring[0], 0.0);
  EXPECT_EQ(spring[1], 0.0);
  EXPECT_EQ(spring[2], 0.0);
}

// --- stability of plastic loading: kc/kp is the same for every pair of spheres
TEST(PlasticStability, RatioDoesNotDependOnTheRadii) {
  ClayParameters p = soil();
  p.cohesion = 100e3;
  p.elasticLimit = 0.003;
  const PairCoefficients c = pairCoefficients(p);
  const double ratio = cohesionToPlasticStiffness(c, false);
  EXPECT_NEAR(ratio, 2 * c.cohesionStress / (c.stiffnessModulus * c.plasticStiffnessRatio), 1e-12);
  for (double rb : {0.004, 0.006, 0.010, 0.040}) {
    const ContactConstants k = contactConstants(c, 0.004, rb, 1e-3);
    EXPECT_NEAR(k.kc / k.kp, ratio, 1e-12 * ratio) << "rb = " << rb;
  }
  // on a wall: 2 s/(lp S_wall), whatever the radius
  for (double ra : {0.002, 0.007}) {
    const ContactConstants w = contactConstants(c, ra, 0.0, 1e-3);
    EXPECT_NEAR(w.kc / w.kp, cohesionToPlasticStiffness(c, true), 1e-12);
  }
}

TEST(PlasticStability, YieldLineLoadingCollapsesBeyondKp) {
  ClayParameters p = soil();
  p.cohesion = 100e3;
  p.elasticLimit = 0.003;
  p.cohesionK3 = 1.0;
  const double r = 0.004;
  // a cohesion that puts kc at 1.25 kp (the parameter check refuses such a
  // pair; the law itself shows why)
  ClayParameters q = p;
  q.cohesion = p.cohesion * 1.25 / cohesionToPlasticStiffness(pairCoefficients(p), false);
  const ContactConstants unstable = contactConstants(pairCoefficients(q), r, 2.5 * r, 1e-3);
  EXPECT_NEAR(unstable.kc / unstable.kp, 1.25, 1e-12);
  EXPECT_NE(checkPair(q, "types 1-1"), "");
  EXPECT_EQ(checkPair(p, "types 1-1"), "");
  // past the elastic limit the force grows as (kp - kc) per unit overlap:
  // here it falls, the contact collapses into itself
  NormalHistory h;
  const double de = unstable.elasticOverlap;
  const NormalForce f1 = at(unstable, h, 2 * de);
  const NormalForce f2 = at(unstable, h, 3 * de);
  EXPECT_NEAR((f2.total - f1.total) / de, unstable.kp - unstable.kc, 1e-6 * unstable.kp);
  EXPECT_LT(f2.total, f1.total);
}
