// Errors are values across the storage API: whatever a body throws (std::bad_alloc from a
// large collection's copy, std::length_error...) comes back as an Error, never as an exception.
#pragma once

#include <exception>
#include <new>

#include "core/base/result.h"

namespace reebdex {

template <class Body>
auto without_exceptions(Body&& body) -> decltype(body()) {
  try {
    return body();
  } catch (const std::bad_alloc&) {
    return make_error("out_of_memory", "not enough memory for the index");
  } catch (const std::exception& e) {
    return make_error("storage_error", e.what());
  }
}

}  // namespace reebdex
