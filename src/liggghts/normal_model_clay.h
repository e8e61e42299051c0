/* LIGGGHTS-Clay: 'model clay', the normal part of the clay contact law of
   López Bravo et al. (section 2.1) for pair gran and fix wall/gran.
   This file only translates between LIGGGHTS and the pure law in
   src/law/clay_law.h; see docs/contact-model.md for the equations.
   Follows LIGGGHTS' model-header convention, so it can also be dropped into
   a LIGGGHTS source tree (with clay_law.h, clay_parameters.h and
   clay_property_table.h). */
#ifdef NORMAL_MODEL
NORMAL_MODEL(CLAY, clay, 20)
#else
#ifndef NORMAL_MODEL_CLAY_H_
#define NORMAL_MODEL_CLAY_H_

#include "atom.h"
#include "comm.h"
#include "contact_models.h"
#include "error.h"
#include "fix_mesh_surface.h"
#include "fix_wall_gran.h"
#include "force.h"
#include "normal_model_base.h"
#include "update.h"

#include "clay_contact_step.h"
#include "clay_law.h"
#include "clay_model_link.h"
#include "clay_property_table.h"
#include "clay_timestep.h"

#include <cstdio>
#include <mpi.h>
#include <vector>

namespace LIGGGHTS {
namespace ContactModels {

template <> class NormalModel<CLAY> : public NormalModelBase {
public:
  NormalModel(LAMMPS *lmp, IContactHistorySetup *hsetup, class ContactModelBase *c)
      : NormalModelBase(lmp, hsetup, c), hsetup_(hsetup), isWall_(c->is_wall()) {
    // history: plastic and maximum overlap, and one code for the bond state
    // and the step of the last touch (4 step + state, exact in a double up to
    // 2^51 steps): 6 doubles per contact with the shear spring (bench/).
    // LIGGGHTS keeps a pair's history while it stays in the neighbour list,
    // also after the bodies separate (surfacesClose is only called within
    // the contact distance factor); the step tells a continuing contact
    // from a new one.
    historyOffset_ = hsetup->add_history_value("clayPlasticOverlap", "0");
    hsetup->add_history_value("clayMaxOverlap", "0");
    hsetup->add_history_value("clayTouchStepAndBond", "0");
    c->add_history_offset("clay_normal", historyOffset_);
    // tangential clay reads the bond-breaking rules and mu from this table
    clay::registerTable(c, &table_);
    owner_ = c;
  }
  ~NormalModel() { clay::unregisterTable(owner_, &table_); }

  inline void registerSettings(Settings &) {}
  inline void postSettings(IContactHistorySetup *, ContactModelBase *cmb) {
    // with 'tangential clay' a new contact also starts with a fresh shear spring
    shearOffset_ = cmb->get_history_offset("clay_shear");
    // with 'rolling_friction clay' also with a relaxed bending spring (rolling_model_clay.h)
    bendOffset_ = cmb->get_history_offset("clay_bend");
    // any other tangential model limits the shear force by coefficientFriction
    // times the net normal force, which is near zero for a bonded contact at
    // rest: the cohesive term of the Mohr-Coulomb strength is lost (the run
    // is allowed, e.g. for a cohesionless check, but not silently). Once per process: a deck
    // with a pair style and six walls would say it seven times
    static bool warned = false;
    if (shearOffset_ < 0 && comm->me == 0 && !warned && (warned = true))
      error->warning(FLERR, "model clay without 'tangential clay': the shear force is limited by "
                            "coefficientFriction x the net normal force, so bonded contacts lose "
                            "the cohesive shear strength of eq. 6 (docs/contact-model.md)");
  }

  inline void connectToProperties(PropertyRegistry &registry) {
    // a wall's pairs are checked as sphere-on-wall contacts (stiffness in series)
    int wallLo = 0, wallHi = 0;
    if (isWall_) {
      if (auto *fwg = dynamic_cast<LAMMPS_NS::FixWallGran *>(hsetup_)) {
        if (fwg->is_mesh_wall() && fwg->n_meshes() > 0) {
          // a mesh wall's type is its meshes' (fix mesh/surface ... type N); the
          // wall fix learns it only after this call, and says 1 until then
          wallLo = fwg->mesh_list()[0]->min_type();
          wallHi = fwg->mesh_list()[0]->max_type();
          for (int m = 1; m < fwg->n_meshes(); ++m) {
            wallLo = std::min(wallLo, fwg->mesh_list()[m]->min_type());
            wallHi = std::max(wallHi, fwg->mesh_list()[m]->max_type());
          }
        } else {
          wallLo = fwg->min_type();
          wallHi = fwg->max_type();
        }
      } else {
        wallLo = 1; // unknown wall type: check every pair as a wall (stricter)
        wallHi = registry.max_type();
      }
    }
    table_.read(lmp, registry.max_type(), "model clay", wallLo, wallHi);
    checkBending(wallLo, wallHi);
    if (force->cg_active())
      error->cg(FLERR, "model clay");
  }

  inline double stressStrainExponent() { return 1.0; }

  inline void surfacesIntersect(SurfacesIntersectData &sidata, ForceData &i_forces,
                                ForceData &j_forces) {
    if (sidata.contact_flags)
      *sidata.contact_flags |= CONTACT_NORMAL_MODEL;
    const clay::PairCoefficients &pc = table_.pair(sidata.itype, sidata.jtype);
    const double rb = sidata.is_wall ? 0.0 : sidata.radj;
    const clay::ContactConstants k = clay::contactConstants(pc, sidata.radi, rb, sidata.meff);

    double *const hist = &sidata.contact_history[historyOffset_];
    double *const spring = shearOffset_ >= 0 ? &sidata.contact_history[shearOffset_] : nullptr;
    double *const moment = bendOffset_ >= 0 ? &sidata.contact_history[bendOffset_] : nullptr;
    const bool updateHistory = sidata.computeflag && sidata.shearupdate;
    const clay::NormalStepResult f = clay::normalStep(k, sidata.deltan, sidata.vn, hist, spring,
                                                      update->ntimestep, updateHistory, moment);
    // The Mohr-Coulomb shear strength goes to 'tangential clay' in sidata.Ft,
    // a field of LIGGGHTS' contact data that no stock model reads; keeping
    // it out of the history saves memory traffic per contact (bench/).
    sidata.Ft = f.strength;

    sidata.Fn = f.total;
    sidata.kn = k.kn;
    sidata.kt = k.ks;
    sidata.gamman = k.etaN;
    sidata.gammat = k.etaS;

    if (sidata.is_wall) {
      const double fn = f.total * sidata.area_ratio;
      i_forces.delta_F[0] = fn * sidata.en[0];
      i_forces.delta_F[1] = fn * sidata.en[1];
      i_forces.delta_F[2] = fn * sidata.en[2];
    } else {
      i_forces.delta_F[0] = f.total * sidata.en[0];
      i_forces.delta_F[1] = f.total * sidata.en[1];
      i_forces.delta_F[2] = f.total * sidata.en[2];
      j_forces.delta_F[0] = -i_forces.delta_F[0];
      j_forces.delta_F[1] = -i_forces.delta_F[1];
      j_forces.delta_F[2] = -i_forces.delta_F[2];
    }
  }

  // The bodies no longer overlap: the attraction of eq. 6 is zero at touching,
  // so a bond cannot hold beyond it; the contact ends (a new one starts fresh).
  inline void surfacesClose(SurfacesCloseData &scdata, ForceData &, ForceData &) {
    if (scdata.contact_flags)
      *scdata.contact_flags &= ~CONTACT_NORMAL_MODEL;
    clay::endContact(&scdata.contact_history[historyOffset_], nullptr);
  }

  // Called once per step by pair gran (not by walls): at the start of every
  // run, and when the particles or the time step change, the time step is
  // checked against the stability limit of the stiffest contact the particles
  // can make (LIGGGHTS' check/timestep/gran estimates Hertz and Rayleigh times
  // from the Young's moduli, not the springs of eq. 2). Collective: every rank
  // computes the pair forces each step.
  void beginPass(SurfacesIntersectData &, ForceData &, ForceData &) {
    if (update->firststep == checkedRun_ && atom->natoms == checkedAtoms_ &&
        update->dt == checkedDt_)
      return;
    checkedRun_ = update->firststep;
    checkedAtoms_ = atom->natoms;
    checkedDt_ = update->dt;
    checkTimeStep();
  }
  void endPass(SurfacesIntersectData &, ForceData &, ForceData &) {}

protected:
  // clayBondBendingRatio acts through 'rolling_friction clay' only (rolling_model_clay.h): a
  // pair style without it would run the bonds without their bending strength, a change of
  // physics the deck did not ask for, so that is an error; a wall without it is allowed
  // (its contacts' bonds then roll freely on the wall) and says so once per process. A wall
  // makes only the pairs with its own types [wallLo, wallHi].
  void checkBending(int wallLo, int wallHi) {
    if (bendOffset_ >= 0)
      return;
    const int n = table_.ntypes();
    for (int i = 1; i <= n; ++i)
      for (int j = isWall_ ? wallLo : 1; j <= (isWall_ ? wallHi : n); ++j) {
        if (!(table_.pair(i, j).bondBendingRatio > 0.0))
          continue;
        char msg[400];
        std::snprintf(msg, sizeof msg,
                      "model clay: clayBondBendingRatio (r_b, unit -) = %g for types %d-%d needs "
                      "'rolling_friction clay' in this %s: without it the bonds carry no moment "
                      "(docs/reference/rolling_clay.md)",
                      table_.pair(i, j).bondBendingRatio, i, j,
                      isWall_ ? "wall (fix wall/gran)" : "pair style (pair_style gran)");
        if (!isWall_)
          error->all(FLERR, msg);
        static bool warned = false;
        if (comm->me == 0 && !warned && (warned = true))
          error->warning(FLERR, msg);
        return;
      }
  }

  void checkTimeStep() {
    const int n = table_.ntypes();
    std::vector<double> local(n + 1, 0.0), radiusPerMass(n + 1, 0.0);
    const double *radius = atom->radius;
    const double *rmass = atom->rmass;
    const int *type = atom->type;
    for (int i = 0; i < atom->nlocal; ++i) {
      const double m = rmass ? rmass[i] : atom->mass[type[i]];
      if (m > 0.0 && radius[i] / m > local[type[i]])
        local[type[i]] = radius[i] / m;
    }
    MPI_Allreduce(local.data(), radiusPerMass.data(), n + 1, MPI_DOUBLE, MPI_MAX, world);
    const clay::StiffestContact s = clay::stiffestContact(table_.all(), radiusPerMass, n);
    if (!(s.omega2 > 0.0))
      return;
    char what[160];
    std::snprintf(what, sizeof what, "%s types %d-%d", s.wall ? "sphere-wall" : "sphere-sphere",
                  s.typeA, s.typeB);
    const double dt = update->dt;
    if (dt > s.stabilityLimit) {
      char msg[512];
      std::snprintf(msg, sizeof msg,
                    "model clay: timestep %g s exceeds the stability limit %g s of the stiffest "
                    "contact the particles can make (%s, contact time t_c = %g s); accurate "
                    "runs need far less: the project's decks take t_c/stepsPerContact "
                    "(input/common/timestep.liggghts; docs/contact-model.md, time step)",
                    dt, s.stabilityLimit, what, s.contactDuration);
      error->all(FLERR, msg);
    }
    if (comm->me == 0 && dt != reportedDt_ && dt > s.contactDuration / kAccurateStepsPerContact) {
      // runs, but less accurately than the decks' t_c/15 (t_c/10 lowered the UCS secant
      // modulus by 4.5 %, bench/README.md's time-step study)
      char msg[320];
      std::snprintf(msg, sizeof msg,
                    "model clay: timestep %g s = t_c/%.3g is coarser than t_c/%g, below which the "
                    "results depend on the time step (%s, t_c = %g s; docs/contact-model.md, time step)",
                    dt, s.contactDuration / dt, kAccurateStepsPerContact, what, s.contactDuration);
      error->warning(FLERR, msg);
    }
    if (comm->me == 0 && dt != reportedDt_) {
      reportedDt_ = dt;
      char msg[256];
      std::snprintf(msg, sizeof msg,
                    "model clay: stiffest contact %s, t_c = %g s; timestep %g s = t_c/%.3g "
                    "(stability limit %g s)",
                    what, s.contactDuration, dt, s.contactDuration / dt, s.stabilityLimit);
      error->message(FLERR, msg);
    }
  }

  // the coarsest time step the time-step study found accurate: t_c/10 (docs/contact-model.md)
  static constexpr double kAccurateStepsPerContact = 10.0;
  clay::PropertyTable table_;
  IContactHistorySetup *hsetup_ = nullptr;
  const void *owner_ = nullptr;
  bool isWall_ = false;
  int historyOffset_ = -1;
  int shearOffset_ = -1;
  int bendOffset_ = -1;
  LAMMPS_NS::bigint checkedRun_ = -1;
  LAMMPS_NS::bigint checkedAtoms_ = -1;
  double checkedDt_ = -1.0;
  double reportedDt_ = -1.0;
};

} // namespace ContactModels
} // namespace LIGGGHTS

#endif // NORMAL_MODEL_CLAY_H_
#endif
