// An environment with just integrator settings and contacts, as most simulation tests need.
#pragma once

#include <utility>

#include "allmin/simulation/environment.hpp"

namespace allmin::test {

inline Environment environment(const IntegratorSettings& settings = {},
                               ContactModel contacts = {}) {
  Environment e;
  e.integrator = settings;
  e.contacts = std::move(contacts);
  return e;
}

}  // namespace allmin::test
