// Tier 1: the stiffest-contact bound that the adapter checks time steps with.
#include "clay_timestep.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace clay;

namespace {

// types 1, 2: soil of E1, E2; type 3: steel (walls only)
std::vector<PairCoefficients> table(double e1, double e2) {
  const double e[4] = {0, e1, e2, 2e11};
  std::vector<PairCoefficients> c(16);
  for (int a = 1; a <= 3; ++a)
    for (int b = 1; b <= 3; ++b) {
      ClayParameters p;
      p.youngsA = e[a];
      p.youngsB = e[b];
      p.poissonA = p.poissonB = 0.35;
      p.dampingRatio = 0.3;
      p.friction = 0.1;
      c[a * 4 + b] = pairCoefficients(p);
    }
  return c;
}

double mass(double r) { return 2500.0 * 4.0 / 3.0 * M_PI * r * r * r; }

} // namespace

TEST(TimeStep, EqualSmallestSpheresAreTheStiffestContact) {
  // one soil type of 4-10 mm spheres: the stiffest contact is two 4 mm spheres,
  // kn = E pi r/2, meff = m/2: omega^2 = E pi r/m, the same as a 4 mm sphere on
  // a rigid wall and stiffer than on steel (E E_w/(E+E_w) < E)
  const double r = 0.004, m = mass(r);
  const std::vector<double> x = {0, r / m, 0, 0};
  const StiffestContact s = stiffestContact(table(1.2e8, 1.2e8), x, 3);
  const ContactConstants k = contactConstants(table(1.2e8, 1.2e8)[1 * 4 + 1], r, r, m / 2);
  EXPECT_NEAR(s.omega2, k.kn / (m / 2), 1e-9 * s.omega2);
  EXPECT_FALSE(s.wall);
  EXPECT_EQ(s.typeA, 1);
  EXPECT_EQ(s.typeB, 1);
  EXPECT_NEAR(s.contactDuration, contactDuration(k.kn, m / 2), 1e-12 * s.contactDuration);
  EXPECT_NEAR(s.stabilityLimit, stabilityLimit(k.kn, m / 2, 0.3), 1e-12 * s.stabilityLimit);
}

TEST(TimeStep, BoundCoversUnequalTypesAndWalls) {
  // type 2 is stiffer soil: the bound must cover every real contact
  const double r1 = 0.004, r2 = 0.006;
  const std::vector<double> x = {0, r1 / mass(r1), r2 / mass(r2), 0};
  const std::vector<PairCoefficients> c = table(1e8, 4e8);
  const StiffestContact s = stiffestContact(c, x, 3);
  const double pairs[][2] = {{r1, r1}, {r1, r2}, {r2, r2}};
  const int types[][2] = {{1, 1}, {1, 2}, {2, 2}};
  for (int i = 0; i < 3; ++i) {
    const double ma = mass(pairs[i][0]), mb = mass(pairs[i][1]);
    const double meff = ma * mb / (ma + mb);
    const ContactConstants k =
        contactConstants(c[types[i][0] * 4 + types[i][1]], pairs[i][0], pairs[i][1], meff);
    EXPECT_LE(k.kn / meff, s.omega2 * (1 + 1e-12));
  }
  for (int t = 1; t <= 2; ++t) {
    const double r = t == 1 ? r1 : r2;
    const ContactConstants wall = contactConstants(c[t * 4 + 3], r, 0.0, mass(r));
    EXPECT_LE(wall.kn / mass(r), s.omega2 * (1 + 1e-12));
  }
  // the bound is attained by the stiffest real pair (two type-2 spheres)
  const ContactConstants k22 = contactConstants(c[2 * 4 + 2], r2, r2, mass(r2) / 2);
  EXPECT_NEAR(s.omega2, k22.kn / (mass(r2) / 2), 1e-9 * s.omega2);
}

TEST(TimeStep, NoParticlesNoLimit) {
  const StiffestContact s = stiffestContact(table(1e8, 1e8), {0, 0, 0, 0}, 3);
  EXPECT_EQ(s.omega2, 0.0);
  EXPECT_TRUE(std::isinf(s.stabilityLimit));
}
