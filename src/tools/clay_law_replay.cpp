// clay-law-replay: drives the pure clay law (src/law/clay_law.h) along an
// overlap history read from standard input, one "delta deltaDot" pair per
// line (m, m/s), and prints "F_total F_repulsive F_cohesive bond_state" per
// line (N). Where delta <= 0 the contact ends and its history is cleared, as
// LIGGGHTS does. Used by the engine tests and by docs/plot_contact_law.py.
//   clay-law-replay --youngs 5e6 [--youngs-b E_b (body b or the wall; default --youngs)] --poisson 0.3 --friction 0.5 --damping 0
//     --cohesion 1e5 --elastic-limit 0.002 [--k3 1 --k4 1 --plastic-ratio 0.5
//     --breakage-limit 0 --alpha 1 --beta 1 --gamma 1] --ra R [--rb R] --meff M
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
      {"--meff", -1}};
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
  const std::string bad = clay::checkPair(p, "the replay");
  if (!bad.empty()) {
    std::cerr << "clay-law-replay: " << bad << "\n";
    return 1;
  }
  const clay::ContactConstants k =
      clay::contactConstants(clay::pairCoefficients(p), v["--ra"], v["--rb"], v["--meff"]);
  clay::NormalHistory h;
  double delta, rate;
  while (std::cin >> delta >> rate) {
    if (delta <= 0) {
      h = clay::NormalHistory();
      std::printf("0 0 0 0\n");
      continue;
    }
    const clay::NormalForce f = clay::normalForce(k, delta, rate, h);
    std::printf("%.12g %.12g %.12g %g\n", f.total, f.repulsive, f.cohesive, h.bondState);
  }
  return 0;
}
