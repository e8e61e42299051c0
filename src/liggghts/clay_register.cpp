// Registers 'model clay', 'tangential clay' and 'rolling_friction clay' with the stock LIGGGHTS
// library at load time: model keywords in ContactModels::Factory, concrete
// pair styles and walls in the PairStyles/Walls factories (docs/contact-model.md,
// engine facts). Runs before main(), so also before any
// read_restart re-creates a pair style from its stored hash.
#include "contact_models.h"
#include "fix_insert_stream.h" // must precede fix_insert_stream_predefined.h (pair_gran_base.h)
#include "fix_wall_gran_base.h"
#include "granular_pair_style.h"
#include "granular_wall.h"
#include "pair_gran_base.h"

#include "clay_generic_loop.h"
#include "clay_pair_loop.h"
#include "clay_styles.h"
#include "normal_model_clay.h"
#include "rolling_model_clay.h"
#include "tangential_model_clay.h"

using namespace LIGGGHTS;
using namespace LIGGGHTS::ContactModels;

namespace {

template <typename T>
PairStyles::IGranularPairStyle *createPair(LAMMPS_NS::LAMMPS *lmp, LAMMPS_NS::PairGran *parent,
                                           int64_t hash) {
  return new T(lmp, parent, hash);
}

template <typename T>
Walls::IGranularWall *createWall(LAMMPS_NS::LAMMPS *lmp, LAMMPS_NS::FixWallGran *parent,
                                 int64_t hash) {
  return new T(lmp, parent, hash);
}

// The pair style of one combination: LIGGGHTS' generic loop, which logs that it runs
// (clay_generic_loop.h), except for the combination the plug-in's own loop covers
// (clay_pair_loop.h)
template <typename Model> struct PairLoop { typedef clay::GenericPairLoop<Model> type; };
template <> struct PairLoop<clay::ClayContactModel> { typedef clay::OwnPairLoop type; };

template <int M, int T, int C, int R, int S> void registerStyle() {
  typedef GranStyle<M, T, C, R, S> Style;
  typedef ContactModel<Style> Model;
  PairStyles::Factory::instance().addStyle("gran", Style::HASHCODE,
                                           &createPair<typename PairLoop<Model>::type>);
  Walls::Factory::instance().addStyle("gran", Style::HASHCODE, &createWall<Walls::Granular<Model>>);
}

struct ClayRegistration {
  ClayRegistration() {
    ContactModels::Factory &models = ContactModels::Factory::instance();
    models.addNormalModel("clay", CLAY);
    models.addTangentialModel("clay", TANGENTIAL_CLAY);
    models.addRollingModel("clay", ROLLING_CLAY);
#define CLAY_REGISTER(M, T, C, R, S) registerStyle<M, T, C, R, S>();
    CLAY_FOR_EACH_STYLE(CLAY_REGISTER)
#undef CLAY_REGISTER
  }
};

const ClayRegistration registration;

} // namespace

// Referenced by main() so that a static link keeps this object file.
extern "C" int liggghts_clay_registered() {
  return CLAY;
}
