// Anchor translation unit of the core module.
#include "common/error.hpp"
#include "solver/core/constants.hpp"
#include "solver/core/vec.hpp"
