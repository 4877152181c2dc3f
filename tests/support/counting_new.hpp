// How many times a global operator new has run in this binary; see
// counting_new.cpp, which replaces them.
#pragma once

#include <cstdint>

namespace autochroma::testing {

int64_t allocationCount();

}  // namespace autochroma::testing
