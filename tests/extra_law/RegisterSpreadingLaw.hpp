#pragma once
// The "one line" of adding a law, for the registry's own test build: the alternatives appended to
// ConductanceLaw (src/tdem/thermal/ConductanceLaw.hpp reads this header when the build names it
// in TDEM_EXTRA_CONDUCTANCE_LAW_HEADER). A law that ships goes straight into the variant instead.

#include "laws/SpreadingLaw.hpp"

#define TDEM_EXTRA_CONDUCTANCE_LAWS , tdem::SpreadingLaw
