/* LIGGGHTS-Clay: 'tangential clay', the shear part of the clay law (eqs. 3-5)
   with a Mohr-Coulomb limit at the contact: friction on the repulsive force
   plus the cohesive term of eq. 6 while the bond holds; with the brittle-bond
   option (clayBrittleBond 1) or a bond shear strength of its own
   (clayBondShearRatio) a bonded contact that slides breaks for good. LIGGGHTS' own
   'tangential history' limits by coeffFrict*|Fn| of the net normal force,
   which is near zero for a bonded contact at equilibrium; hence this model.
   Translation only: the law is clay::shearForce in src/law/clay_law.h. */
#ifdef TANGENTIAL_MODEL
TANGENTIAL_MODEL(TANGENTIAL_CLAY, clay, 20)
#else
#ifndef TANGENTIAL_MODEL_CLAY_H_
#define TANGENTIAL_MODEL_CLAY_H_

#include "contact_models.h"
#include "error.h"
#include "tangential_model_base.h"
#include "update.h"

#include "clay_contact_step.h"
#include "clay_law.h"
#include "clay_model_link.h"
#include "clay_property_table.h"

namespace LIGGGHTS {
namespace ContactModels {

template <> class TangentialModel<TANGENTIAL_CLAY> : public TangentialModelBase {
public:
  TangentialModel(LAMMPS *lmp, IContactHistorySetup *hsetup, class ContactModelBase *c)
      : TangentialModelBase(lmp, hsetup, c) {
    // the shear spring flips sign when i and j swap (newton flag 1)
    springOffset_ = hsetup->add_history_value("clayShearX", "1");
    hsetup->add_history_value("clayShearY", "1");
    hsetup->add_history_value("clayShearZ", "1");
    // model clay clears the spring when a contact starts afresh
    c->add_history_offset("clay_shear", springOffset_);
  }

  inline void registerSettings(Settings &) {}

  inline void postSettings(IContactHistorySetup *, ContactModelBase *cmb) {
    normalOffset_ = cmb->get_history_offset("clay_normal");
    table_ = clay::findTable(cmb);
    if (normalOffset_ < 0 || !table_)
      error->all(FLERR, "tangential clay needs 'model clay' as its normal model");
  }

  // coefficientFriction, clayBrittleBond and clayBondShearRatio are read and
  // checked by model clay (whose connectToProperties runs before this one),
  // which hands over the strength they enter and shares its table. Without
  // pairs whose bonds break in shear the contact loop never looks the pair up.
  inline void connectToProperties(PropertyRegistry &) {
    anyBreaking_ = false;
    for (const clay::PairCoefficients &pc : table_->all())
      anyBreaking_ = anyBreaking_ || pc.breaksInShear;
  }

  inline void surfacesIntersect(const SurfacesIntersectData &sidata, ForceData &i_forces,
                                ForceData &j_forces) {
    if (sidata.contact_flags)
      *sidata.contact_flags |= CONTACT_TANGENTIAL_MODEL;
    double *const spring = &sidata.contact_history[springOffset_];

    // Mohr-Coulomb strength mu F_rep + F_coh, from model clay (sidata.Ft)
    const double vt[3] = {sidata.vtr1, sidata.vtr2, sidata.vtr3};
    double ft[3];
    const bool updateHistory = sidata.computeflag && sidata.shearupdate;
    const clay::PairCoefficients *pc =
        anyBreaking_ ? &table_->pair(sidata.itype, sidata.jtype) : nullptr;
    clay::ContactConstants kc;
    if (pc && pc->breaksInShear)
      kc = clay::contactConstants(*pc, sidata.radi, sidata.is_wall ? 0.0 : sidata.radj, sidata.meff);
    clay::shearStep(sidata.kt, sidata.gammat, sidata.Ft, pc, &kc, sidata.deltan, sidata.en, vt,
                    update->dt, updateHistory, &sidata.contact_history[normalOffset_], spring, ft);

    // torque from the tangential force at the contact point (as tangential history)
    const double *en = sidata.en;
    const double tor1 = en[1] * ft[2] - en[2] * ft[1];
    const double tor2 = en[2] * ft[0] - en[0] * ft[2];
    const double tor3 = en[0] * ft[1] - en[1] * ft[0];
    if (sidata.is_wall) {
      const double a = sidata.area_ratio;
      i_forces.delta_F[0] += ft[0] * a;
      i_forces.delta_F[1] += ft[1] * a;
      i_forces.delta_F[2] += ft[2] * a;
      i_forces.delta_torque[0] += -sidata.cri * tor1 * a;
      i_forces.delta_torque[1] += -sidata.cri * tor2 * a;
      i_forces.delta_torque[2] += -sidata.cri * tor3 * a;
    } else {
      i_forces.delta_F[0] += ft[0];
      i_forces.delta_F[1] += ft[1];
      i_forces.delta_F[2] += ft[2];
      i_forces.delta_torque[0] += -sidata.cri * tor1;
      i_forces.delta_torque[1] += -sidata.cri * tor2;
      i_forces.delta_torque[2] += -sidata.cri * tor3;
      j_forces.delta_F[0] -= ft[0];
      j_forces.delta_F[1] -= ft[1];
      j_forces.delta_F[2] -= ft[2];
      j_forces.delta_torque[0] += -sidata.crj * tor1;
      j_forces.delta_torque[1] += -sidata.crj * tor2;
      j_forces.delta_torque[2] += -sidata.crj * tor3;
    }
  }

  inline void surfacesClose(SurfacesCloseData &scdata, ForceData &, ForceData &) {
    if (scdata.contact_flags)
      *scdata.contact_flags &= ~CONTACT_TANGENTIAL_MODEL;
    double *const spring = &scdata.contact_history[springOffset_];
    spring[0] = spring[1] = spring[2] = 0.0; // as clay::endContact
  }

  inline void beginPass(SurfacesIntersectData &, ForceData &, ForceData &) {}
  inline void endPass(SurfacesIntersectData &, ForceData &, ForceData &) {}

private:
  int springOffset_ = -1;
  int normalOffset_ = -1;
  const clay::PropertyTable *table_ = nullptr;
  bool anyBreaking_ = false;
};

} // namespace ContactModels
} // namespace LIGGGHTS

#endif // TANGENTIAL_MODEL_CLAY_H_
#endif
