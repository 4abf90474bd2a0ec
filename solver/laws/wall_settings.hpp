// The particle-wall settings a wall may override ([[walls]] friction and cohesive, the
// [cone] vessel's wall_friction and wall_cohesive): the one place the laws resolve a
// wall's friction and cohesion against the case-wide defaults.
#pragma once

namespace fbvv::io {
struct Case;
struct WallSpec;
}  // namespace fbvv::io

namespace fbvv::laws {

/// Friction of walls without one of their own: contact.wall_friction, else contact.friction.
double default_wall_friction(const io::Case& c);
/// Friction of wall w: its own (>= 0), else default_wall_friction.
double wall_friction(const io::Case& c, const io::WallSpec& w);
/// Whether the law's cohesion acts on wall w: its own setting, else the law's default.
bool wall_cohesive(const io::WallSpec& w, bool law_default);
/// True when some wall needs a law of its own (its material, friction or cohesion): the
/// laws then carry one wall law per wall.
bool has_wall_of_its_own(const io::Case& c);

}  // namespace fbvv::laws
