// Tier 1: the bond's bending (src/law/clay_bending.h) against analytic values
// (docs/contact-model.md, bond bending).
#include "clay_bending.h"
#include "clay_law.h"
#include "clay_test_soils.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace clay;

namespace {

// the soil of the law's cohesive tests (bonded once pressed past 5e-7 m, plastic past 1e-5 m)
// with damping, and the bond's bending
ClayParameters bondedSoil(double bendingRatio, double radiusRatio = 1.0) {
  ClayParameters p = clay_test::cohesiveSoil();
  p.dampingRatio = 0.3;
  p.bondBendingRatio = bendingRatio;
  p.bondRadiusRatio = radiusRatio;
  return p;
}

constexpr double kR = 0.005;    // both spheres, m
constexpr double kMeff = 1e-3;  // kg
constexpr double kDt = 1e-6;    // s

struct Contact {
  PairCoefficients c;
  ContactConstants k;
  BendingConstants b;
  NormalHistory h;
  NormalForce f;
  explicit Contact(const ClayParameters &p, double rb = kR)
      : c(pairCoefficients(p)), k(contactConstants(c, kR, rb, kMeff)),
        b(bendingConstants(c, k, kR, rb, kMeff)) {
    // pressed past its elastic limit (bonded), unloaded to its equilibrium: zero net load
    normalForce(k, 4e-5, 0.0, h);
    f = normalForce(k, equilibriumOverlap(k, h), 0.0, h);
  }
};

const double kEn[3] = {0, 0, 1};

} // namespace

TEST(Bending, OffByDefault) {
  ClayParameters p = bondedSoil(0.0);
  EXPECT_EQ(ClayParameters().bondBendingRatio, 0.0);
  Contact c(p);
  EXPECT_EQ(c.b.kr, 0.0);
  double moment[3] = {1, 2, 3}, torque[3];
  const double w[3] = {10, 0, 0};
  EXPECT_FALSE(bendingMoment(c.b, c.f, c.h.bondState, kEn, w, kDt, true, moment, torque));
  EXPECT_EQ(torque[0], 0.0);
  EXPECT_EQ(moment[0], 0.0); // a contact without bending carries no moment
}

TEST(Bending, StiffnessAndStrengthOfTheBondsDisc) {
  // a = lambda_b R_min; kr = kn a^2/4; M_b / F_rep = r_b a/4; etaR = 2 beta sqrt(0.4 meff R^2 kr)
  for (double lambda : {1.0, 0.5}) {
    Contact c(bondedSoil(0.7, lambda));
    const double a = lambda * kR;
    EXPECT_NEAR(c.b.kr, c.k.kn * a * a / 4, 1e-12 * c.b.kr);
    EXPECT_NEAR(c.b.strengthPerRepulsion, 0.7 * a / 4, 1e-15);
    EXPECT_NEAR(c.b.etaR, 2 * 0.3 * std::sqrt(0.4 * kMeff * kR * kR * c.b.kr), 1e-12 * c.b.etaR);
  }
  // the smaller sphere's radius sets the disc; on a wall the sphere's own
  Contact unequal(bondedSoil(1.0), 2 * kR);
  EXPECT_NEAR(unequal.b.strengthPerRepulsion, kR / 4, 1e-15);
  Contact wall(bondedSoil(1.0), 0.0);
  EXPECT_NEAR(wall.b.kr, wall.k.kn * kR * kR / 4, 1e-12 * wall.b.kr);
}

TEST(Bending, TheSpringGrowsWithTheRotationAndTheDashpotResists) {
  Contact c(bondedSoil(1.0));
  double moment[3] = {0, 0, 0}, torque[3];
  const double w[3] = {2.0, 0, 0}; // rad/s, bending (perpendicular to en)
  ASSERT_FALSE(bendingMoment(c.b, c.f, c.h.bondState, kEn, w, kDt, true, moment, torque));
  EXPECT_NEAR(moment[0], -c.b.kr * 2.0 * kDt, 1e-12 * c.b.kr * kDt);
  EXPECT_NEAR(torque[0], moment[0] - c.b.etaR * 2.0, 1e-12 * std::fabs(torque[0]));
  for (int i = 1; i < 10; ++i)
    bendingMoment(c.b, c.f, c.h.bondState, kEn, w, kDt, true, moment, torque);
  EXPECT_NEAR(moment[0], -10 * c.b.kr * 2.0 * kDt, 1e-10 * std::fabs(moment[0]));
  EXPECT_EQ(moment[1], 0.0);
  EXPECT_EQ(moment[2], 0.0);
}

TEST(Bending, TwistDoesNotLoadTheSpring) {
  Contact c(bondedSoil(1.0));
  double moment[3] = {0, 0, 0}, torque[3];
  const double w[3] = {0, 0, 5.0}; // about the normal
  bendingMoment(c.b, c.f, c.h.bondState, kEn, w, kDt, true, moment, torque);
  EXPECT_EQ(moment[0], 0.0);
  EXPECT_EQ(moment[1], 0.0);
  EXPECT_EQ(moment[2], 0.0);
  EXPECT_EQ(torque[2], 0.0);
}

TEST(Bending, TheSpringStaysInTheTangentPlane) {
  Contact c(bondedSoil(1.0));
  double moment[3] = {1e-6, 0, 1e-6}, torque[3]; // a spring left from a normal along x
  const double none[3] = {0, 0, 0};
  bendingMoment(c.b, c.f, c.h.bondState, kEn, none, kDt, true, moment, torque);
  EXPECT_EQ(moment[2], 0.0);
  EXPECT_EQ(moment[0], 1e-6);
}

TEST(Bending, AtZeroNetLoadTheBondBreaksAtItsBendingStrength) {
  // F_rep = F_coh at zero net load: M_b = r_b F_coh a/4; the moment on the step before the
  // break is below it, within one step's increment kr w dt
  const double rb = 0.8;
  Contact c(bondedSoil(rb));
  ASSERT_NEAR(c.f.repulsive, c.f.cohesive, 1e-9 * c.f.cohesive);
  double moment[3] = {0, 0, 0}, torque[3];
  const double w[3] = {0, 3.0, 0};
  int step = 0;
  double before = 0.0;
  for (; step < 1000000; ++step) {
    before = std::fabs(moment[1]);
    if (bendingMoment(c.b, c.f, c.h.bondState, kEn, w, kDt, true, moment, torque))
      break;
  }
  const double strength = rb * c.f.cohesive * kR / 4;
  const double increment = c.b.kr * 3.0 * kDt;
  ASSERT_LT(step, 1000000);
  EXPECT_LE(before, strength);
  EXPECT_GT(before + increment, strength);
  EXPECT_EQ(moment[1], 0.0); // the moment goes with the bond
  EXPECT_EQ(torque[1], 0.0);
  // broken (the caller stores kBroken): no attraction, no moment from then on
  c.h.bondState = kBroken;
  const NormalForce next = normalForce(c.k, 4e-5, 0.0, c.h);
  EXPECT_EQ(next.cohesive, 0.0);
  EXPECT_FALSE(bendingMoment(c.b, next, c.h.bondState, kEn, w, kDt, true, moment, torque));
  EXPECT_EQ(torque[1], 0.0);
}

TEST(Bending, CompressionStrengthensTheBondTensionWeakensIt) {
  Contact c(bondedSoil(1.0));
  NormalHistory h = c.h;
  const double deq = equilibriumOverlap(c.k, h);
  // the same moment: held pressed beyond equilibrium, broken when pulled below it
  const double m0 = 0.9 * c.f.cohesive * kR / 4;
  const double none[3] = {0, 0, 0};
  double torque[3];
  const NormalForce pressed = normalForce(c.k, deq * 1.05, 0.0, h, false);
  const NormalForce pulled = normalForce(c.k, deq * 0.9, 0.0, h, false);
  ASSERT_GT(pressed.repulsive, c.f.repulsive);
  ASSERT_LT(pulled.repulsive, 0.9 * c.f.repulsive);
  double m1[3] = {m0, 0, 0}, m2[3] = {m0, 0, 0};
  EXPECT_FALSE(bendingMoment(c.b, pressed, kBonded, kEn, none, kDt, true, m1, torque));
  EXPECT_EQ(torque[0], m0);
  EXPECT_TRUE(bendingMoment(c.b, pulled, kBonded, kEn, none, kDt, true, m2, torque));
}

TEST(Bending, AnUnbondedContactRollsFreely) {
  Contact c(bondedSoil(1.0));
  double moment[3] = {0, 0, 0}, torque[3];
  const double w[3] = {5.0, 0, 0};
  for (double state : {double(kUnbonded), double(kBroken)}) {
    EXPECT_FALSE(bendingMoment(c.b, c.f, state, kEn, w, kDt, true, moment, torque));
    EXPECT_EQ(torque[0], 0.0);
    EXPECT_EQ(moment[0], 0.0);
  }
}

TEST(Bending, WithoutAHistoryUpdateNothingIsStoredAndNothingBreaks) {
  Contact c(bondedSoil(1.0));
  const double strength = c.f.cohesive * kR / 4;
  double big[3] = {2 * strength, 0, 0}, small[3] = {0.5 * strength, 0, 0}, torque[3];
  const double w[3] = {4.0, 0, 0};
  EXPECT_FALSE(bendingMoment(c.b, c.f, kBonded, kEn, w, kDt, false, big, torque));
  EXPECT_EQ(big[0], 2 * strength); // not stored, not broken
  EXPECT_EQ(torque[0], 0.0);       // and a moment beyond the strength is not applied
  EXPECT_FALSE(bendingMoment(c.b, c.f, kBonded, kEn, w, kDt, false, small, torque));
  EXPECT_EQ(small[0], 0.5 * strength);
  EXPECT_NEAR(torque[0], 0.5 * strength - c.b.etaR * 4.0, 1e-12 * strength);
}

TEST(Bending, TheRotationIsSlowerThanTheNormalSpring) {
  // kr / I_eff = 0.625 lambda^2 kn / meff < kn / meff: dt = t_c/15 covers it
  Contact c(bondedSoil(1.0));
  EXPECT_NEAR(c.b.kr / (0.4 * kMeff * kR * kR), 0.625 * c.k.kn / kMeff, 1e-9 * c.k.kn / kMeff);
}
