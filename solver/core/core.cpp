// Anchor translation unit of the core module.
#include "solver/core/constants.hpp"
#include "common/error.hpp"
#include "solver/core/vec.hpp"
