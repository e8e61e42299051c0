// The pair style of every registered combination with model clay that the plug-in's own loop
// (clay_pair_loop.h) does not cover (a rolling friction model, a tangential model other than
// clay): LIGGGHTS' generic loop, unchanged, which says so in the log once per pair style, so
// that a user who reads "contacts computed by" learns which loop ran for every deck. A deck that
// asks such a combination for the own loop ('clayLoop own') stops with an error that names the
// combination the own loop covers: a silent fall-back would hide that the deck does not get
// what it asked for. 'clayLoop generic' is accepted (it is what runs). Translation only.
#ifndef CLAY_GENERIC_LOOP_H
#define CLAY_GENERIC_LOOP_H

#include "clay_pair_loop.h"

#include <vector>

namespace clay {

template <typename Model>
class GenericPairLoop : public LIGGGHTS::PairStyles::Granular<Model> {
  typedef LIGGGHTS::PairStyles::Granular<Model> Generic;

public:
  GenericPairLoop(LAMMPS_NS::LAMMPS *lmp, LAMMPS_NS::PairGran *parent, int64_t hash)
      : Generic(lmp, parent, hash), lmp_(lmp) {}

  void settings(int nargs, char **args, LIGGGHTS::IContactHistorySetup *hsetup) override {
    bool own = false, named = false;
    std::vector<char *> rest = argumentsWithoutLoop(lmp_, nargs, args, own, named);
    if (named && own)
      lmp_->error->all(FLERR, "pair_style gran: clayLoop own covers 'model clay tangential clay' without "
                              "rolling friction only; this pair style runs on LIGGGHTS' generic loop: "
                              "remove clayLoop own or write clayLoop generic");
    Generic::settings(nargs, rest.data(), hsetup);
  }

  void init_granular() override {
    Generic::init_granular();
    if (reported_)
      return;
    reported_ = true;
    if (lmp_->comm->me == 0)
      lmp_->error->message(FLERR, "pair gran model clay: contacts computed by the generic LIGGGHTS loop "
                                  "(the own loop covers model clay tangential clay without rolling "
                                  "friction only)");
  }

private:
  LAMMPS_NS::LAMMPS *lmp_;
  bool reported_ = false;
};

} // namespace clay

#endif
