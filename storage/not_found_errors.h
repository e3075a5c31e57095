// The errors for a name that names nothing, one wording each wherever they are raised (the
// storage's writes and reads, the catalog's checks, the searches), so that a client matching on
// the code sees the same message for the same cause.
#pragma once

#include <string>

#include "core/base/result.h"

namespace reebdex {

inline Error collection_not_found(const std::string& name) {
  return make_error("collection_not_found", "no collection named " + name);
}

// The name names another collection than the one a write was prepared against: that one was
// deleted and a new one made with its name (CollectionVersion).
inline Error collection_replaced(const std::string& name) {
  return make_error("collection_replaced",
                    "collection " + name +
                        " was deleted and another collection of that name made while the write "
                        "was prepared: nothing was written to the new one");
}

inline Error model_not_found(const std::string& collection, const std::string& id) {
  return make_error("model_not_found", "collection " + collection + " has no model " + id);
}

inline Error alias_not_found(const std::string& name) {
  return make_error("alias_not_found", "no alias named " + name);
}

}  // namespace reebdex
