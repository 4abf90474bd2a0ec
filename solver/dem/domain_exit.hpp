// Particles that leave the domain box. A particle whose centre is beyond a
// non-periodic face of the box has escaped the walls that should hold it: through a
// face declared an outlet it is removed (counted, with the time and face recorded),
// through any other face the run stops with ParticleLeftDomain naming the particle,
// the face and the remedies. Checked at each neighbour-list build: between builds no
// particle moves more than half the skin, so an escape is caught within skin/2.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "solver/core/vec.hpp"
#include "solver/dem/periodic_box.hpp"

namespace fbvv::dem {

/// Box faces in the order x_min, x_max, y_min, y_max, z_min, z_max.
enum class BoxFace : int { x_min, x_max, y_min, y_max, z_min, z_max };
constexpr int kBoxFaces = 6;
/// "x_min", ... (the case-file spelling).
const char* box_face_name(BoxFace f);

/// A particle left the domain through a face that is not an outlet.
class ParticleLeftDomain : public NumericalError {
 public:
  using NumericalError::NumericalError;
};

/// A particle removed at an outlet.
struct DomainExitEvent {
  std::uint32_t id = 0;  ///< stable particle id
  double time = 0;       ///< [s] (the neighbour build that found it)
  BoxFace face = BoxFace::x_min;
  double mass = 0;  ///< [kg]
};

/// Which faces of the box are outlets.
struct OutletFaces {
  std::array<bool, kBoxFaces> outlet{};
  bool any() const;
};

/// The face particle x is beyond (-1: inside the box in every checked direction).
/// Only the first `dimension` directions are checked, and no periodic one; a box of no
/// extent in a direction (max <= min, as a default PeriodicBox built in code) leaves
/// that direction unbounded.
int face_left(const Vec3& x, const PeriodicBox& box, int dimension);

}  // namespace fbvv::dem
