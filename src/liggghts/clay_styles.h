// The (normal, tangential, cohesion, rolling, surface) combinations of the
// granular pair style and wall that LIGGGHTS-Clay registers. The stock
// library's fall-back combination only knows its own models, so every
// combination a deck may name with 'model clay' is listed here explicitly.
// Rolling ids: 0 off, 1 cdt, 2 epsd, 3 epsd2, 4 epsd3 (LIGGGHTS 3.8.0), 20 clay (the bond's
// bending, rolling_model_clay.h).
#ifndef CLAY_STYLES_H
#define CLAY_STYLES_H

#define CLAY_FOR_EACH_ROLLING(X, T)                                                                \
  X(CLAY, T, COHESION_OFF, ROLLING_OFF, SURFACE_DEFAULT)                                           \
  X(CLAY, T, COHESION_OFF, ROLLING_CDT, SURFACE_DEFAULT)                                           \
  X(CLAY, T, COHESION_OFF, ROLLING_EPSD, SURFACE_DEFAULT)                                          \
  X(CLAY, T, COHESION_OFF, ROLLING_EPSD2, SURFACE_DEFAULT)                                         \
  X(CLAY, T, COHESION_OFF, ROLLING_EPSD3, SURFACE_DEFAULT)                                         \
  X(CLAY, T, COHESION_OFF, ROLLING_CLAY, SURFACE_DEFAULT)

#define CLAY_FOR_EACH_STYLE(X)                                                                     \
  CLAY_FOR_EACH_ROLLING(X, TANGENTIAL_CLAY)                                                        \
  CLAY_FOR_EACH_ROLLING(X, TANGENTIAL_HISTORY)                                                     \
  CLAY_FOR_EACH_ROLLING(X, TANGENTIAL_NO_HISTORY)

#endif
