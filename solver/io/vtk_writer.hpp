// Particle snapshots as legacy VTK PolyData (ASCII), which ParaView opens: points
// with radius, velocity, angular velocity and id arrays (use a Glyph filter with the
// radius array to draw spheres).
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "solver/core/vec.hpp"

namespace fbvv::io {

struct ParticleSnapshot {
  double time = 0;  ///< [s]
  std::vector<Vec3> position;
  std::vector<Vec3> velocity;
  std::vector<Vec3> angular_velocity;
  std::vector<double> radius;
  std::vector<unsigned> id;
  /// Optional per-particle integer labels (e.g. agglomerate id); empty = none.
  std::vector<int> label;
  std::string label_name = "label";
};

/// Writes the snapshot (to a temporary name, then renamed into place).
void write_vtk_snapshot(const ParticleSnapshot& s, const std::filesystem::path& file);

}  // namespace fbvv::io
