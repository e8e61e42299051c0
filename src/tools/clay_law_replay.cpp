// clay-law-replay: drives the pure clay law (src/law/clay_law.h) along an
// overlap history read from standard input, one "delta deltaDot" pair per
// line (m, m/s), and prints "F_total F_repulsive F_cohesive bond_state" per
// line (N). Where delta <= 0 the contact ends and its history is cleared, as
// LIGGGHTS does. Used by the engine tests and by postprocess/plot_contact_law.py.
// With --shear-dt DT each line has a third column, the tangential relative
// speed vt (m/s, along one fixed tangent), the shear spring is advanced by
// vt DT per line and a fifth column gives the shear force on body a (N);
// --brittle 1 applies the brittle-bond rule (bondedShearForce); --bond-shear-ratio R
// (> 0) a bond shear strength of its own, --friction-net 1 friction on the net
// compression, --cohesion-strain-limit EPS the cap of eq. 6, --bond-tensile-strength PA
// a bond's tensile strength of its own (docs/contact-model.md).
//   clay-law-replay --youngs 5e6 [--youngs-b E_b (body b or the wall; default --youngs)] --poisson 0.3 --friction 0.5 --damping 0
//     --cohesion 1e5 --elastic-limit 0.002 [--k3 1 --k4 1 --plastic-ratio 0.5
//     --breakage-limit 0 --alpha 1 --beta 1 --gamma 1 --brittle 0 --bond-shear-ratio 0
//     --friction-net 0 --cohesion-strain-limit 1 --bond-tensile-strength 0 --shear-dt DT] --ra R
//     [--rb R] --meff M
#include "clay_law.h"
#include "clay_parameters.h"

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <map>
#include <string>

int main(int argc, char **argv) {
  std::map<std::string, double> v = {
      {"--youngs", -1},        {"--youngs-b", -1},  {"--poisson", 0.3},  {"--friction", 0.5},
      {"--damping", 0.0},      {"--cohesion", 0.0}, {"--elastic-limit", 0.5},
      {"--k3", 1.0},           {"--k4", 1.0},       {"--plastic-ratio", 0.5},
      {"--breakage-limit", 0}, {"--alpha", 1.0},    {"--beta", 1.0},
      {"--gamma", 1.0},        {"--ra", -1},        {"--rb", 0.0},
      {"--meff", -1},          {"--brittle", 0.0},  {"--shear-dt", 0.0},
      {"--bond-shear-ratio", 0.0}, {"--friction-net", 0.0}, {"--cohesion-strain-limit", 1.0},
      {"--bond-tensile-strength", 0.0}};
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!v.count(argv[i])) {
      std::cerr << "clay-law-replay: unknown option " << argv[i] << "\n";
      return 1;
    }
    v[argv[i]] = std::atof(argv[i + 1]);
  }
  if (v["--youngs"] <= 0 || v["--ra"] <= 0 || v["--meff"] <= 0) {
    std::cerr << "clay-law-replay: --youngs, --ra and --meff are required and > 0\n";
    return 1;
  }
  clay::ClayParameters p;
  p.youngsA = v["--youngs"];
  p.youngsB = v["--youngs-b"] > 0 ? v["--youngs-b"] : v["--youngs"]; // body b or the wall
  p.poissonA = p.poissonB = v["--poisson"];
  p.friction = v["--friction"];
  p.dampingRatio = v["--damping"];
  p.cohesion = v["--cohesion"];
  p.elasticLimit = v["--elastic-limit"];
  p.cohesionK3 = v["--k3"];
  p.cohesionK4 = v["--k4"];
  p.plasticStiffnessRatio = v["--plastic-ratio"];
  p.breakageLimit = v["--breakage-limit"];
  p.alphaK = v["--alpha"];
  p.betaK = v["--beta"];
  p.gammaK = v["--gamma"];
  p.brittleBond = v["--brittle"];
  p.bondShearRatio = v["--bond-shear-ratio"];
  p.frictionOnNetForce = v["--friction-net"];
  p.cohesionStrainLimit = v["--cohesion-strain-limit"];
  p.bondTensileStrength = v["--bond-tensile-strength"];
  const std::string bad = clay::checkPair(p, "the replay");
  if (!bad.empty()) {
    std::cerr << "clay-law-replay: " << bad << "\n";
    return 1;
  }
  const clay::PairCoefficients pc = clay::pairCoefficients(p);
  const clay::ContactConstants k = clay::contactConstants(pc, v["--ra"], v["--rb"], v["--meff"]);
  const double shearDt = v["--shear-dt"];
  const bool breaks = pc.breaksInShear;
  const double en[3] = {1.0, 0.0, 0.0};
  double spring[3] = {0.0, 0.0, 0.0};
  clay::NormalHistory h;
  double delta, rate, vtSpeed = 0.0;
  while (std::cin >> delta >> rate && (shearDt <= 0 || std::cin >> vtSpeed)) {
    if (delta <= 0) {
      h = clay::NormalHistory();
      spring[0] = spring[1] = spring[2] = 0.0;
      std::printf(shearDt > 0 ? "0 0 0 0 0\n" : "0 0 0 0\n");
      continue;
    }
    const clay::NormalForce f = clay::normalForce(k, delta, rate, h);
    if (shearDt <= 0) {
      std::printf("%.12g %.12g %.12g %g\n", f.total, f.repulsive, f.cohesive, h.bondState);
      continue;
    }
    const double vt[3] = {0.0, vtSpeed, 0.0};
    double force[3];
    clay::bondedShearForce(k, f, breaks, h, en, vt, shearDt, true, spring, force);
    std::printf("%.12g %.12g %.12g %g %.12g\n", f.total, f.repulsive, f.cohesive, h.bondState,
                force[1]);
  }
  return 0;
}
