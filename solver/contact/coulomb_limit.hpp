// Coulomb's limit on a tangential contact force (Tsuji et al. 1992; Kuwagi 2000
// K36-K37): |F_t| <= mu |F_n|. When the trial force exceeds it the contact slides: the
// force is scaled onto the limit and the tangential spring truncated to the length that
// carries it, so the spring does not keep storing the slip.
#pragma once
#include "solver/core/vec.hpp"

namespace fbvv::contact {

/// Caps `ft` [N] at `cap` = mu |F_n| [N]; truncates `spring` [m] (stiffness [N/m], 0 =
/// no spring). Returns true if the contact slides.
inline bool apply_coulomb_limit(Vec3& ft, Vec3& spring, double stiffness, double cap) {
  // |F_t|^2 against cap^2 first: a sticking contact (the common case) takes no root.
  if (!(ft.squaredNorm() > cap * cap)) return false;
  const double ft_norm = ft.norm();
  if (!(ft_norm > cap)) return false;
  ft *= cap / ft_norm;
  if (stiffness > 0) spring = -ft / stiffness;
  return true;
}

}  // namespace fbvv::contact
