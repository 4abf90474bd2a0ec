// Coarse-grained drag (docs/decisions.md, "Coarse graining"): a parcel of diameter l d
// standing for l^3 particles of diameter d feels l^3 times the drag of one of them at the
// same voidage and slip, for Gidaspow (both branches) and for Kuwagi's dilute Wen-Yu
// branch (per particle); Kuwagi's dense Ergun force is per cell volume, shared by the
// cell's parcels, so a cell's total drag is the real bed's. The reference is the same
// coefficient computed for the real particle (coarse_graining = 1) times l^3.
#include <gtest/gtest.h>

#include <cmath>

#include "solver/coupling/gidaspow_particle_force.hpp"
#include "solver/coupling/kuwagi_particle_force.hpp"
#include "solver/coupling/voidage_mapping.hpp"

using namespace fbvv;
using namespace fbvv::coupling;

namespace {

struct OneCell {
  fluid::StaggeredGrid g{{1, 1, 0.0, 1e-2, 0.0, 1e-2}};
  fluid::GeometryMask mask = fluid::open_mask(g);
  GasAtCells gas;
  std::vector<double> volume{1e-4 * 1e-2};  // 1 cm x 1 cm x depth 1 cm
  OneCell() {
    gas.velocity[0] = Eigen::VectorXd::Constant(1, 0.1);
    gas.velocity[1] = Eigen::VectorXd::Constant(1, 0.6);
    for (auto& gp : gas.pressure_gradient) gp.setZero(1);
  }
  /// The drag coefficient [kg/s] of one particle of radius r at voidage eps.
  double coefficient(int law, double r, double eps, double l) {
    ParticleCellMap map(g, MappingKernel::cell_centre);
    map.update({Vec3(5e-3, 5e-3, 5e-3)});
    VoidageField f;
    map_voidage(g, mask, map, {r}, {3, 1e-2, Voidage2DTo3D::hoomans, 0.01}, f);
    f.voidage[0] = eps;  // the bed's voidage, not this one particle's
    DragEntries e;
    const std::vector<Vec3> v{Vec3(0, -0.05, 0)};
    if (law == 0) {
      GidaspowParams p;
      p.viscosity = 1.8e-5;
      p.density = 1.2;
      p.shape_factor = 0.82;
      p.drag_scale = 0.25;
      gidaspow_particle_coefficients(map, f, volume, gas, v, {r}, p, e, l);
    } else {
      kuwagi_particle_coefficients(map, f, volume, gas, v, {r}, 1e-2, {1.8e-5, 1.2, 0.8}, false, e,
                                   l);
    }
    return e.drag[0];
  }
};

}  // namespace

TEST(CoarseGrainedDrag, ParcelFeelsItsParticlesDrag) {
  OneCell cell;
  const double r = 29e-6;
  for (double l : {2.0, 5.0, 10.0})
    for (double eps : {0.5, 0.87}) {  // dense and dilute branches
      const double real = cell.coefficient(0, r, eps, 1.0);
      const double parcel = cell.coefficient(0, l * r, eps, l);
      EXPECT_NEAR(parcel / real, l * l * l, 1e-12 * l * l * l)
          << "gidaspow l=" << l << " eps=" << eps;
    }
  for (double l : {2.0, 5.0}) {  // Kuwagi dilute: per particle, x l^3
    const double real = cell.coefficient(1, r, 0.9, 1.0);
    const double parcel = cell.coefficient(1, l * r, 0.9, l);
    EXPECT_NEAR(parcel / real, l * l * l, 1e-12 * l * l * l) << "kuwagi dilute l=" << l;
  }
  // Kuwagi dense: the cell's Ergun force beta V_cell / n, the same for any parcel size
  // (one parcel in the cell here).
  const double dense_real = cell.coefficient(1, r, 0.5, 1.0);
  EXPECT_NEAR(cell.coefficient(1, 4 * r, 0.5, 4.0) / dense_real, 1.0, 1e-12);
}
