// Anchor translation unit of the contact module (the laws are header-only so the
// DEM force loop can inline them).
#include "solver/contact/hertz_mindlin.hpp"
#include "solver/contact/linear_spring_dashpot.hpp"
