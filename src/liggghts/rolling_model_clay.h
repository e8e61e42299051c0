/* LIGGGHTS-Clay: 'rolling_friction clay', a bond that resists bending: while a contact of
   'model clay' is bonded, a bending spring carries the moment of its spheres' relative
   rotation up to the bond's bending strength, where the bond breaks for good (an option,
   clayBondBendingRatio > 0; docs/contact-model.md, bond bending). Contacts without a bond
   roll freely, as in the paper's law. Translation only: the law is clay::bendingMoment in
   src/law/clay_bending.h. */
#ifdef ROLLING_MODEL
ROLLING_MODEL(ROLLING_CLAY, clay, 20)
#else
#ifndef ROLLING_MODEL_CLAY_H_
#define ROLLING_MODEL_CLAY_H_

#include "atom.h"
#include "comm.h"
#include "contact_models.h"
#include "error.h"
#include "rolling_model_base.h"
#include "update.h"

#include "clay_bending.h"
#include "clay_law.h"
#include "clay_model_link.h"
#include "clay_property_table.h"

namespace LIGGGHTS {
namespace ContactModels {

template <> class RollingModel<ROLLING_CLAY> : public RollingModelBase {
public:
  RollingModel(LAMMPS *lmp, IContactHistorySetup *hsetup, class ContactModelBase *c)
      : RollingModelBase(lmp, hsetup, c) {
    // the bending spring's moment on body i, N m: it flips sign when i and j swap
    momentOffset_ = hsetup->add_history_value("clayBendX", "1");
    hsetup->add_history_value("clayBendY", "1");
    hsetup->add_history_value("clayBendZ", "1");
    // model clay relaxes it when a contact starts afresh, and finds it for its checks
    c->add_history_offset("clay_bend", momentOffset_);
  }

  inline void registerSettings(Settings &) {}

  inline void postSettings(IContactHistorySetup *, ContactModelBase *cmb) {
    normalOffset_ = cmb->get_history_offset("clay_normal");
    table_ = clay::findTable(cmb);
    if (normalOffset_ < 0 || !table_)
      error->all(FLERR, "rolling_friction clay needs 'model clay' as its normal model");
  }

  // clayBondBendingRatio and clayBondRadiusRatio are read and checked by model clay, whose
  // table this model shares. Without any pair whose bonds resist bending the model does
  // nothing: said once, since the deck asked for it.
  inline void connectToProperties(PropertyRegistry &) {
    anyBending_ = false;
    for (const clay::PairCoefficients &pc : table_->all())
      anyBending_ = anyBending_ || pc.bondBendingRatio > 0.0;
    static bool warned = false;
    if (!anyBending_ && comm->me == 0 && !warned && (warned = true))
      error->warning(FLERR, "rolling_friction clay: clayBondBendingRatio is not set for any type "
                            "pair: no bond resists bending (docs/reference/rolling_clay.md)");
  }

  inline void surfacesIntersect(SurfacesIntersectData &sidata, ForceData &i_forces,
                                ForceData &j_forces) {
    if (sidata.contact_flags)
      *sidata.contact_flags |= CONTACT_ROLLING_MODEL;
    double *const moment = &sidata.contact_history[momentOffset_];
    const clay::PairCoefficients &pc = table_->pair(sidata.itype, sidata.jtype);
    const bool updateHistory = sidata.computeflag && sidata.shearupdate;
    if (!anyBending_ || !(pc.bondBendingRatio > 0.0)) {
      if (updateHistory)
        moment[0] = moment[1] = moment[2] = 0.0;
      return;
    }
    // the normal force of this step again, from the history model clay (and tangential clay,
    // if a bond broke in shear) left, at the same overlap and without a history update
    const double rb = sidata.is_wall ? 0.0 : sidata.radj;
    const clay::ContactConstants k = clay::contactConstants(pc, sidata.radi, rb, sidata.meff);
    double *const hist = &sidata.contact_history[normalOffset_];
    clay::NormalHistory h;
    h.plasticOverlap = hist[0];
    h.maxOverlap = hist[1];
    h.bondState = clay::touchBondState(hist[2]);
    const clay::NormalForce f = clay::normalForce(k, sidata.deltan, 0.0, h, false);
    const clay::BendingConstants b = clay::bendingConstants(pc, k, sidata.radi, rb, sidata.meff);

    // omega_i - omega_j; a wall does not turn (the decks' walls move without rotating)
    const double *wi = atom->omega[sidata.i];
    double wrel[3] = {wi[0], wi[1], wi[2]};
    if (!sidata.is_wall) {
      const double *wj = atom->omega[sidata.j];
      wrel[0] -= wj[0];
      wrel[1] -= wj[1];
      wrel[2] -= wj[2];
    }
    double torque[3];
    if (clay::bendingMoment(b, f, h.bondState, sidata.en, wrel, update->dt, updateHistory, moment,
                            torque))
      hist[2] = clay::encodeTouch(clay::touchStep(hist[2]), clay::kBroken);

    if (sidata.is_wall) {
      const double a = sidata.area_ratio;
      i_forces.delta_torque[0] += torque[0] * a;
      i_forces.delta_torque[1] += torque[1] * a;
      i_forces.delta_torque[2] += torque[2] * a;
    } else {
      i_forces.delta_torque[0] += torque[0];
      i_forces.delta_torque[1] += torque[1];
      i_forces.delta_torque[2] += torque[2];
      j_forces.delta_torque[0] -= torque[0];
      j_forces.delta_torque[1] -= torque[1];
      j_forces.delta_torque[2] -= torque[2];
    }
  }

  inline void surfacesClose(SurfacesCloseData &scdata, ForceData &, ForceData &) {
    if (scdata.contact_flags)
      *scdata.contact_flags &= ~CONTACT_ROLLING_MODEL;
    double *const moment = &scdata.contact_history[momentOffset_];
    moment[0] = moment[1] = moment[2] = 0.0;
  }

  inline void beginPass(SurfacesIntersectData &, ForceData &, ForceData &) {}
  inline void endPass(SurfacesIntersectData &, ForceData &, ForceData &) {}

private:
  int momentOffset_ = -1;
  int normalOffset_ = -1;
  const clay::PropertyTable *table_ = nullptr;
  bool anyBending_ = false;
};

} // namespace ContactModels
} // namespace LIGGGHTS

#endif // ROLLING_MODEL_CLAY_H_
#endif
