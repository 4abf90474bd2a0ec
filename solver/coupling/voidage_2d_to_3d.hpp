// Voidage of a one-layer (2D) particle bed for the gas equations (physics notes §2,
// "decide"). Two conversions of the area fraction eps_2D seen in a cell:
//
//  layer    the particles are spheres in a layer of thickness delta (default one
//           diameter): eps_3D = 1 - sum V_p / (A_cell delta); for equal spheres
//           eps_3D = 1 - (2 d / (3 delta)) (1 - eps_2D). Limits: eps_2D = 1 -> 1;
//           hexagonal packing (eps_2D = 1 - pi/(2 sqrt 3)) -> 0.3954 at delta = d.
//  hoomans  Hoomans et al. (1996): eps_3D = 1 - (2 / sqrt(pi sqrt 3)) (1 - eps_2D)^(3/2),
//           which maps hexagonal 2D packing onto the 3D close packing (eps_3D =
//           1 - pi/(3 sqrt 2) = 0.2595) and keeps eps_3D = 1 at eps_2D = 1.
// The project's default is hoomans (it preserves the packing limit, so a 2D bed at
// its densest has the drag of a close-packed 3D bed); layer is the option.
#pragma once
#include <string>

namespace fbvv::coupling {

enum class Voidage2DTo3D { hoomans, layer };

/// Parses "hoomans" | "layer" (fbvv::InputError otherwise, naming `key`).
Voidage2DTo3D voidage_conversion_from_string(const std::string& s, const std::string& key);

/// Hoomans 1996 conversion; eps_2d in [0, 1].
double hoomans_voidage(double eps_2d);

/// Layer conversion for equal spheres of diameter d in a layer of thickness delta > 0;
/// throws fbvv::InputError when the layer cannot hold the particles (result < 0).
double layer_voidage(double eps_2d, double d, double delta);

/// Layer conversion from the particle volume in a cell of area A and depth delta.
double layer_voidage_from_volume(double particle_volume, double cell_area, double delta);

/// Dispatch for equal spheres (delta used by `layer` only).
double voidage_3d(Voidage2DTo3D method, double eps_2d, double d, double delta);

}  // namespace fbvv::coupling
