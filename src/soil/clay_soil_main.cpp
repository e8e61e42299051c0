// clay-soil: soil state (dry bulk density, water content) -> the paper's
// Table 2 macro properties -> model clay parameters. See --help and
// docs/soil-properties.md. Exit status: 0 fine, 1 bad command line or input,
// 2 the regressions give non-physical values for a quantity the model uses.
#include "soil_coefficients_file.h"
#include "soil_mapping.h"
#include "soil_report.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <stdexcept>
#include <string>

namespace {

const char *kUsage =
    "usage: clay-soil --density G --water W [options]\n"
    "  --density G           dry bulk density, g/cm^3 (> 0)\n"
    "  --water W             gravimetric water content, % of dry weight (>= 0)\n"
    "  --pan-density G       two-layer profile: dry bulk density of the pan below\n"
    "  --pan-water W         two-layer profile: water content of the pan, %\n"
    "  --pan-top D           two-layer profile: depth of the pan's top, m (> 0)\n"
    "  --name NAME           name printed in the outputs\n"
    "  --coefficients FILE   your own Table 2 coefficients (docs/soil-properties.md)\n"
    "  --gs GS               specific gravity of the solids (default: Table 1 mean)\n"
    "  --packing-porosity N  porosity of the DEM packing, [0.2, 0.6] (default 0.40)\n"
    "  --poisson NU          Poisson's ratio of the soil, [0, 0.5) (default 0.35)\n"
    "  --damping BETA        damping ratio of eq. 5, [0, 1) (default 0.30)\n"
    "  --brittle-bonds B     1: a bond breaks when its contact slides; 0: it survives\n"
    "                        sliding, the paper's law (default 0)\n"
    "  --stiffness-factor F  the contacts' modulus is F x Table 2's E, the elastic limit and\n"
    "                        k3 / F: the same forces, F times smaller deformations, a stiffer\n"
    "                        packing, a time step / sqrt(F); [0.1, 100] (default 1)\n"
    "  --json                print one JSON object instead of the table\n"
    "  --liggghts FILE       also write a deck fragment of fix property/global lines\n"
    "  --help                this text\n";

double number(const std::string &option, const char *text) {
  char *end = nullptr;
  const double v = std::strtod(text, &end);
  if (end == text || *end != '\0' || !std::isfinite(v))
    throw std::invalid_argument(option + " needs a number, got '" + text + "'");
  return v;
}

void requireRange(const std::string &option, double v, double lo, double hi, bool hiOpen) {
  if (v < lo || (hiOpen ? v >= hi : v > hi))
    throw std::invalid_argument(option + " = " + std::to_string(v) + " is outside its range [" +
                                std::to_string(lo) + ", " + std::to_string(hi) +
                                (hiOpen ? ")" : "]"));
}

} // namespace

int main(int argc, char **argv) {
  std::map<std::string, std::string> opt;
  bool json = false;
  std::string commandLine = "clay-soil";
  try {
    const char *valued[] = {"--density",          "--water",   "--pan-density",  "--pan-water",
                            "--pan-top",          "--name",    "--coefficients", "--gs",
                            "--packing-porosity", "--poisson", "--damping",      "--liggghts",
                            "--brittle-bonds",    "--stiffness-factor"};
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      if (a == "--help" || a == "-h") {
        std::cout << kUsage;
        return 0;
      }
      if (a == "--json") {
        json = true;
        continue;
      }
      bool known = false;
      for (const char *v : valued)
        known = known || a == v;
      if (!known)
        throw std::invalid_argument("unknown option '" + a + "'");
      if (i + 1 >= argc)
        throw std::invalid_argument(a + " needs a value");
      opt[a] = argv[++i];
      if (a != "--liggghts")
        commandLine += " " + a + " " + opt[a];
    }
    if (!opt.count("--density") || !opt.count("--water"))
      throw std::invalid_argument("--density and --water are required");
    const int panOptions =
        opt.count("--pan-density") + opt.count("--pan-water") + opt.count("--pan-top");
    if (panOptions != 0 && panOptions != 3)
      throw std::invalid_argument("a two-layer profile needs all of --pan-density, --pan-water "
                                  "and --pan-top");

    soil::MappingOptions mo;
    // optional assumptions: option, target, valid range [lo, hi] or [lo, hi)
    const struct {
      const char *name;
      double *target;
      double lo, hi;
      bool hiOpen;
    } optional[] = {{"--gs", &mo.specificGravity, 1.0, 5.0, false},
                    {"--packing-porosity", &mo.packingPorosity, 0.2, 0.6, false},
                    {"--poisson", &mo.poissonsRatio, 0.0, 0.5, true},
                    {"--damping", &mo.dampingRatio, 0.0, 1.0, true},
                    {"--brittle-bonds", &mo.brittleBonds, 0.0, 1.0, false},
                    {"--stiffness-factor", &mo.stiffnessFactor, 0.1, 100.0, false}};
    for (const auto &o : optional)
      if (opt.count(o.name)) {
        *o.target = number(o.name, opt[o.name].c_str());
        requireRange(o.name, *o.target, o.lo, o.hi, o.hiOpen);
      }
    if (mo.brittleBonds != 0.0 && mo.brittleBonds != 1.0)
      throw std::invalid_argument("--brittle-bonds must be 0 or 1, got " + opt["--brittle-bonds"]);

    soil::SoilProfile profile;
    profile.table = soil::publishedTable2();
    if (opt.count("--coefficients"))
      profile.userRows = soil::applyCoefficientsFile(opt["--coefficients"], profile.table);
    // a soil state's two options, checked here so that the error names the option
    auto state = [&](const char *densityOption, const char *waterOption) {
      soil::SoilState s{number(densityOption, opt[densityOption].c_str()),
                        number(waterOption, opt[waterOption].c_str())};
      if (!(s.gamma > 0))
        throw std::invalid_argument(std::string(densityOption) + " = " + opt[densityOption] +
                                    ": the dry bulk density must be a number > 0 g/cm^3");
      if (!(s.water >= 0))
        throw std::invalid_argument(std::string(waterOption) + " = " + opt[waterOption] +
                                    ": the water content must be a number >= 0 % of dry weight");
      return s;
    };
    const soil::SoilState upper = state("--density", "--water");
    profile.upper = soil::mapToModel(profile.table, upper, mo);
    profile.name = opt.count("--name")
                       ? opt["--name"]
                       : "gamma " + opt["--density"] + " g/cm^3, w " + opt["--water"] + " %";
    if (panOptions == 3) {
      profile.layered = true;
      profile.panTop = number("--pan-top", opt["--pan-top"].c_str());
      if (!(profile.panTop > 0))
        throw std::invalid_argument("--pan-top must be a depth > 0 m");
      const soil::SoilState pan = state("--pan-density", "--pan-water");
      profile.pan = soil::mapToModel(profile.table, pan, mo);
    }

    std::cout << (json ? soil::jsonReport(profile) : soil::tableReport(profile));
    const bool bad = profile.upper.hasErrors() || (profile.layered && profile.pan.hasErrors());
    if (opt.count("--liggghts")) {
      if (bad) {
        std::cerr << "clay-soil: not writing " << opt["--liggghts"]
                  << ": the regressions give non-physical values (see ERROR lines)\n";
        return 2;
      }
      std::ofstream out(opt["--liggghts"]);
      out << soil::liggghtsFragment(profile, commandLine);
      if (!out)
        throw std::runtime_error("cannot write '" + opt["--liggghts"] + "'");
    }
    return bad ? 2 : 0;
  } catch (const std::exception &e) {
    // a user error is one line (the option, its value, what is allowed), exit status 2,
    // as the project's other command-line tools; --help lists the options
    std::cerr << "clay-soil: error: " << e.what() << " (clay-soil --help lists the options)\n";
    return 2;
  }
}
