// Per-wall friction and cohesion (see wall_settings.hpp).
#include "solver/laws/wall_settings.hpp"

#include "solver/io/case.hpp"

namespace fbvv::laws {

double default_wall_friction(const io::Case& c) {
  return c.contact.wall_friction >= 0 ? c.contact.wall_friction : c.contact.friction;
}

double wall_friction(const io::Case& c, const io::WallSpec& w) {
  return w.friction >= 0 ? w.friction : default_wall_friction(c);
}

bool wall_cohesive(const io::WallSpec& w, bool law_default) {
  return w.cohesive.value_or(law_default);
}

bool has_wall_of_its_own(const io::Case& c) {
  for (const auto& w : c.walls)
    if (w.material != io::WallMaterial::rigid || w.friction >= 0 || w.cohesive.has_value())
      return true;
  return false;
}

}  // namespace fbvv::laws
