// The plug-in's own contact loop for 'pair_style gran model clay tangential clay'
// (no cohesion or rolling model, the default surface model): one pass over
// the neighbour list with the clay law inlined. LIGGGHTS' generic loop
// (PairStyles::Granular in pair_gran_base.h) reaches the same law through
// the normal and tangential sub-models, which the compiler keeps as calls,
// with every intermediate stored in and read back from its contact-data
// struct, and the contact constants (a square root and a division) made
// again for every contact. This loop computes the same quantities in the
// same order (clay_contact_step.h holds the per-contact steps both use), so
// the two agree bit for bit (ctest engine.own_loop), keeps the constants of
// the last (types, radii, masses) combination, and leaves the per-neighbour
// engine features it does not implement to the generic loop, which runs
// instead whenever one of them is active (the log says which loop runs and
// why). Walls keep LIGGGHTS' wall loop: their contacts are a few per cent of
// a bin's (bench/README.md). Translation only, no physics.
#ifndef CLAY_PAIR_LOOP_H
#define CLAY_PAIR_LOOP_H

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "pair_gran.h"
#include "pair_gran_base.h"
#include "update.h"

#include "clay_contact_step.h"
#include "normal_model_clay.h"
#include "tangential_model_clay.h"
#include "clay_model_link.h"
#include "clay_property_table.h"

#include <cmath>
#include <cstring>
#include <set>
#include <string>
#include <vector>

namespace clay {

// The one combination the own loop covers: model clay, tangential clay, no
// cohesion or rolling model, LIGGGHTS' default surface model.
typedef LIGGGHTS::ContactModels::ContactModel<LIGGGHTS::ContactModels::GranStyle<
    LIGGGHTS::ContactModels::CLAY, LIGGGHTS::ContactModels::TANGENTIAL_CLAY,
    LIGGGHTS::ContactModels::COHESION_OFF, LIGGGHTS::ContactModels::ROLLING_OFF,
    LIGGGHTS::ContactModels::SURFACE_DEFAULT>>
    ClayContactModel;

namespace detail {
// The contact model of LIGGGHTS' pair style is private and has no getter; the
// own loop needs it for its begin/end-of-pass calls (model clay's time-step
// check) and as the key of model clay's parameter table. As for the property
// name (clay_property_table.h), an explicit instantiation hands out a pointer
// to that member, read only by this loop.
struct GranularModel {
  typedef ClayContactModel LIGGGHTS::PairStyles::Granular<ClayContactModel>::*type;
  friend type member(GranularModel);
};
// This header is included by one translation unit (clay_register.cpp).
template struct Expose<GranularModel, &LIGGGHTS::PairStyles::Granular<ClayContactModel>::cmodel>;
} // namespace detail

// Which loop a pair style runs: 'clayLoop own' (default) or 'clayLoop generic'
// in the pair_style line, after the model keywords.
inline bool stripLoopKeyword(int &nargs, char **args, bool &own, std::string &error) {
  for (int a = 0; a < nargs; ++a) {
    if (std::strcmp(args[a], "clayLoop") != 0)
      continue;
    if (a + 1 >= nargs) {
      error = "pair_style gran: clayLoop needs a value: own or generic";
      return false;
    }
    if (std::strcmp(args[a + 1], "own") == 0)
      own = true;
    else if (std::strcmp(args[a + 1], "generic") == 0)
      own = false;
    else {
      error = std::string("pair_style gran: clayLoop ") + args[a + 1] +
              " is not a loop: use own (the plug-in's contact loop) or generic (LIGGGHTS')";
      return false;
    }
    for (int b = a; b + 2 < nargs; ++b)
      args[b] = args[b + 2];
    nargs -= 2;
    --a;
  }
  return true;
}

// The pair style's arguments without its clayLoop keyword (nargs updated), the loop it named in
// own (left as it was when it named none) and whether it named one; a bad value stops the deck.
// Shared by the own loop and the generic loop's pair styles (clay_generic_loop.h).
inline std::vector<char *> argumentsWithoutLoop(LAMMPS_NS::LAMMPS *lmp, int &nargs, char **args,
                                                bool &own, bool &named) {
  std::vector<char *> rest(args, args + nargs);
  const int given = nargs;
  std::string message;
  if (!stripLoopKeyword(nargs, rest.data(), own, message))
    lmp->error->all(FLERR, message.c_str());
  named = nargs != given;
  return rest;
}

class OwnPairLoop : public LIGGGHTS::PairStyles::Granular<ClayContactModel> {
  typedef LIGGGHTS::PairStyles::Granular<ClayContactModel> Generic;

public:
  OwnPairLoop(LAMMPS_NS::LAMMPS *lmp, LAMMPS_NS::PairGran *parent, int64_t hash)
      : Generic(lmp, parent, hash), lmp_(lmp) {}

  void settings(int nargs, char **args, LIGGGHTS::IContactHistorySetup *hsetup) override {
    bool named = false;
    std::vector<char *> rest = argumentsWithoutLoop(lmp_, nargs, args, own_, named);
    Generic::settings(nargs, rest.data(), hsetup);
  }

  void init_granular() override {
    Generic::init_granular();
    LIGGGHTS::ContactModelBase *cmodel = &(this->*member(detail::GranularModel()));
    table_ = findTable(cmodel);
    normalOffset_ = Generic::get_history_offset("clay_normal");
    shearOffset_ = Generic::get_history_offset("clay_shear");
    if (!table_ || normalOffset_ < 0 || shearOffset_ < 0)
      lmp_->error->all(FLERR, "clayLoop own: model clay or tangential clay is missing");
    anyBreaking_ = false;
    for (const PairCoefficients &pc : table_->all())
      anyBreaking_ = anyBreaking_ || pc.breaksInShear;
    cacheValid_ = false;
  }

  void compute_force(LAMMPS_NS::PairGran *pg, int eflag, int vflag, int addflag) override {
    const char *why = own_ ? genericReason(pg, addflag) : "clayLoop generic";
    report(why);
    if (why) {
      Generic::compute_force(pg, eflag, vflag, addflag);
      return;
    }
    ownLoop(pg, eflag, vflag);
  }

private:
  // The engine features of the generic loop this one does not implement;
  // any of them active sends the step through the generic loop.
  const char *genericReason(LAMMPS_NS::PairGran *pg, int addflag) {
    LAMMPS_NS::Atom *atom = lmp_->atom;
    if (!atom->sphere_flag || atom->shapetype_flag)
      return "particles that are not spheres";
    if (!pg->listgranhistory)
      return "no contact history list";
    if (pg->storeSumDelta())
      return "multicontact radius expansion";
    if (pg->storeContactForces() || pg->storeContactForcesStress())
      return "contact forces stored per pair (fix contactproperty/atom)";
    if (pg->cpl() && addflag)
      return "compute pair/gran/local";
    if (pg->fr_pair())
      return "rigid bodies (fix rigid)";
    if (pg->store_sum_normal_force())
      return "summed normal forces";
    if (lmp_->modify->n_fixes_style("insert/stream/predefined") > 0)
      return "fix insert/stream/predefined";
    return nullptr;
  }

  // One line on rank 0 the first time a step runs on a loop for a reason, once per
  // pair style (not again for every run of the deck; a
  // compute pair/gran/local sends only the steps it samples to the generic loop).
  void report(const char *why) {
    // the usual step runs on the loop of the step before: nothing to build or look up
    // (the reasons are string literals, so the pointer names the reason)
    if (reportedAny_ && why == lastWhy_)
      return;
    reportedAny_ = true;
    lastWhy_ = why;
    const std::string now = why ? std::string("the generic LIGGGHTS loop (") + why + ")"
                                : std::string("LIGGGHTS-Clay's own loop");
    if (!reported_.insert(now).second)
      return;
    if (lmp_->comm->me == 0)
      lmp_->error->message(
          FLERR, ("pair gran model clay tangential clay: contacts computed by " + now).c_str());
  }

  const ContactConstants &constants(const PairCoefficients &pc, int itype, int jtype,
                                    double radi, double radj, double meff) {
    if (!cacheValid_ || itype != cItype_ || jtype != cJtype_ || radi != cRadi_ ||
        radj != cRadj_ || meff != cMeff_) {
      cached_ = contactConstants(pc, radi, radj, meff);
      cItype_ = itype;
      cJtype_ = jtype;
      cRadi_ = radi;
      cRadj_ = radj;
      cMeff_ = meff;
      cacheValid_ = true;
    }
    return cached_;
  }

  void ownLoop(LAMMPS_NS::PairGran *pg, int eflag, int vflag) {
    using namespace LIGGGHTS::ContactModels;
    if (eflag || vflag)
      pg->ev_setup(eflag, vflag);
    else
      pg->evflag = pg->vflag_fdotr = 0;

    LAMMPS_NS::Atom *atom = lmp_->atom;
    double **x = atom->x;
    double **v = atom->v;
    double **f = atom->f;
    double **omega = atom->omega;
    double **torque = atom->torque;
    const double *radius = atom->radius;
    const double *rmass = atom->rmass;
    const double *mass = atom->mass;
    const int *type = atom->type;
    const int *mask = atom->mask;
    const int nlocal = atom->nlocal;
    const int newton_pair = lmp_->force->newton_pair;
    const int inum = pg->list->inum;
    const int *ilist = pg->list->ilist;
    const int *numneigh = pg->list->numneigh;
    int **firstneigh = pg->list->firstneigh;
    int **first_contact_flag = pg->listgranhistory->firstneigh;
    double **first_contact_hist = pg->listgranhistory->firstdouble;
    const int dnum = pg->dnum();
    const int freeze_group_bit = pg->freeze_group_bit();
    const bool computeflag = pg->computeflag();
    const bool updateHistory = computeflag && pg->shearupdate();
    const double contactDistanceMultiplier =
        lmp_->neighbor->contactDistanceFactor * lmp_->neighbor->contactDistanceFactor;
    const long long step = lmp_->update->ntimestep;
    const double dt = lmp_->update->dt;

    // the sub-models' begin/end of pass (model clay's time-step check)
    ClayContactModel &cmodel = this->*member(detail::GranularModel());
    LIGGGHTS::SurfacesIntersectData sidata;
    LIGGGHTS::ForceData iForces, jForces;
    sidata.is_wall = false;
    cmodel.beginPass(sidata, iForces, jForces);

    for (int ii = 0; ii < inum; ii++) {
      const int i = ilist[ii];
      const double xi = x[i][0], yi = x[i][1], zi = x[i][2];
      const double radi = radius[i];
      int *const contactFlags = first_contact_flag[i];
      double *const allHist = first_contact_hist[i];
      const int *jlist = firstneigh[i];
      const int jnum = numneigh[i];
      const int itype = type[i];

      for (int jj = 0; jj < jnum; jj++) {
        const int j = jlist[jj] & NEIGHMASK;
        const double delx = xi - x[j][0];
        const double dely = yi - x[j][1];
        const double delz = zi - x[j][2];
        const double rsq = delx * delx + dely * dely + delz * delz;
        const double radj = radius[j];
        const double radsum = radi + radj;
        double *const hist = &allHist[dnum * jj];

        if (!(rsq < radsum * radsum)) {
          if (rsq < contactDistanceMultiplier * radsum * radsum) { // as surfacesClose
            contactFlags[jj] &= ~(CONTACT_NORMAL_MODEL | CONTACT_TANGENTIAL_MODEL);
            endContact(&hist[normalOffset_], &hist[shearOffset_]);
          }
          continue;
        }
        contactFlags[jj] |= CONTACT_NORMAL_MODEL | CONTACT_TANGENTIAL_MODEL;

        // geometry and effective mass as LIGGGHTS' pair loop
        const double r = std::sqrt(rsq);
        const double rinv = 1.0 / r;
        const double en[3] = {delx * rinv, dely * rinv, delz * rinv};
        const int jtype = type[j];
        const double mi = rmass ? rmass[i] : mass[itype];
        const double mj = rmass ? rmass[j] : mass[jtype];
        double meff = mi * mj / (mi + mj);
        if (mask[i] & freeze_group_bit)
          meff = mj;
        if (mask[j] & freeze_group_bit)
          meff = mi;

        // relative velocities as LIGGGHTS' default surface model
        const double *vi = v[i], *vj = v[j], *wi = omega[i], *wj = omega[j];
        const double vr1 = vi[0] - vj[0], vr2 = vi[1] - vj[1], vr3 = vi[2] - vj[2];
        const double vn = vr1 * en[0] + vr2 * en[1] + vr3 * en[2];
        const double vt1 = vr1 - vn * en[0], vt2 = vr2 - vn * en[1], vt3 = vr3 - vn * en[2];
        const double deltan = radsum - r;
        const double cri = radi - 0.5 * deltan;
        const double crj = radj - 0.5 * deltan;
        const double wr1 = (cri * wi[0] + crj * wj[0]) * rinv;
        const double wr2 = (cri * wi[1] + crj * wj[1]) * rinv;
        const double wr3 = (cri * wi[2] + crj * wj[2]) * rinv;
        const double vt[3] = {vt1 - (delz * wr2 - dely * wr3), vt2 - (delx * wr3 - delz * wr1),
                              vt3 - (dely * wr1 - delx * wr2)};

        // the clay law: normal part, then shear (as model clay, then tangential clay)
        const PairCoefficients &pc = table_->pair(itype, jtype);
        const ContactConstants &k = constants(pc, itype, jtype, radi, radj, meff);
        double *const normal = &hist[normalOffset_];
        double *const spring = &hist[shearOffset_];
        const NormalStepResult fn = normalStep(k, deltan, vn, normal, spring, step, updateHistory);
        double ft[3];
        shearStep(k.ks, k.etaS, fn.strength, anyBreaking_ ? &pc : nullptr, &k, deltan, en, vt, dt,
                  updateHistory, normal, spring, ft);
        const double tor1 = en[1] * ft[2] - en[2] * ft[1];
        const double tor2 = en[2] * ft[0] - en[0] * ft[2];
        const double tor3 = en[0] * ft[1] - en[1] * ft[0];
        // on i: F_n en + F_t, torque -cri (en x F_t); on j the opposite force and -crj (en x F_t)
        double dFi[3] = {fn.total * en[0], fn.total * en[1], fn.total * en[2]};
        double dFj[3] = {-dFi[0], -dFi[1], -dFi[2]};
        for (int d = 0; d < 3; ++d) {
          dFi[d] += ft[d];
          dFj[d] -= ft[d];
        }
        const double dTi[3] = {-cri * tor1, -cri * tor2, -cri * tor3};
        const double dTj[3] = {-crj * tor1, -crj * tor2, -crj * tor3};

        if (computeflag) {
          const double relaxI = pg->relax(i);
          for (int d = 0; d < 3; ++d) {
            f[i][d] += relaxI * dFi[d];
            torque[i][d] += relaxI * dTi[d];
          }
          if (newton_pair || j < nlocal) {
            const double relaxJ = pg->relax(j);
            for (int d = 0; d < 3; ++d) {
              f[j][d] += relaxJ * dFj[d];
              torque[j][d] += relaxJ * dTj[d];
            }
          }
        }
        if (pg->evflag)
          pg->ev_tally_xyz(i, j, nlocal, newton_pair, 0.0, 0.0, dFi[0], dFi[1], dFi[2], delx,
                           dely, delz);
      }
    }
    cmodel.endPass(sidata, iForces, jForces);
  }

  LAMMPS_NS::LAMMPS *lmp_;
  bool own_ = true;
  const PropertyTable *table_ = nullptr;
  int normalOffset_ = -1;
  int shearOffset_ = -1;
  bool anyBreaking_ = false;
  std::set<std::string> reported_;
  bool reportedAny_ = false;
  const char *lastWhy_ = nullptr;
  // the contact constants of the last contact's (types, radii, effective mass)
  bool cacheValid_ = false;
  int cItype_ = 0, cJtype_ = 0;
  double cRadi_ = 0.0, cRadj_ = 0.0, cMeff_ = 0.0;
  ContactConstants cached_;
};

} // namespace clay

#endif
