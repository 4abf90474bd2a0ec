// Quantities derived from the cell fields at every SIMPLE iteration: the voidage at
// the faces, the values of the fixed (wall, inlet) velocity nodes, the face mass
// fluxes, and the divergence of u.
#pragma once
#include "solver/fluid/gas_state.hpp"

namespace fbvv::fluid {

/// eps at the faces: volume-weighted mean of the two cells; at a boundary face the
/// linear extrapolation from the two cells inside, kept within [min/2, 1] of them.
void update_face_voidage(GasState& s);
/// Boundary values of the fixed nodes: walls 0; inlets U_s / eps_face.
void apply_fixed_values(GasState& s);
/// Mass fluxes from the current velocities.
void update_fluxes(GasState& s);
/// Geometric divergence of u in every fluid cell.
void update_divergence(GasState& s);
/// eps at the corner (k, m) of component `axis`'s layout, volume-weighted over the
/// fluid cells of columns k-1 (if use_low) and k (if use_high) and rows m-1, m.
double corner_voidage(const GasState& s, int axis, int k, int m, bool use_low, bool use_high);

}  // namespace fbvv::fluid
