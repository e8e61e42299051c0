// How 'tangential clay' finds the parameter table of 'model clay' in the same
// contact model. LIGGGHTS gives the sub-models of one ContactModel nothing in
// common but a name -> history-offset map, so model clay registers its table
// here under the ContactModelBase that both are constructed with (one per
// pair style and one per wall fix). Translation only, no physics.
#ifndef CLAY_MODEL_LINK_H
#define CLAY_MODEL_LINK_H

#include <map>

namespace clay {

class PropertyTable;

inline std::map<const void *, const PropertyTable *> &tableRegistry() {
  static std::map<const void *, const PropertyTable *> registry;
  return registry;
}

inline void registerTable(const void *model, const PropertyTable *table) {
  tableRegistry()[model] = table;
}

// Only removes the entry if it is still this table's (a new contact model may
// have been built at the same address since).
inline void unregisterTable(const void *model, const PropertyTable *table) {
  auto it = tableRegistry().find(model);
  if (it != tableRegistry().end() && it->second == table)
    tableRegistry().erase(it);
}

inline const PropertyTable *findTable(const void *model) {
  auto it = tableRegistry().find(model);
  return it == tableRegistry().end() ? nullptr : it->second;
}

} // namespace clay

#endif
