#pragma once
// A fixture for the layer check: io/ must not include workflow/ (see ../../../CheckLayers.cmake).
#include "tdem/core/Error.hpp"
#include "tdem/workflow/Pipeline.hpp"
