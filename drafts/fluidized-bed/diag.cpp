#include <chrono>
#include <cstdio>
#include <cstdlib>
#include "solver/coupling/bed_correlations.hpp"
#include "verification/common/small_fluid_bed.hpp"
using namespace fbvv;
using namespace fbvv::verification;
int main(int argc, char** argv) {
  SmallFluidBedSpec s;
  s.particles = std::atoi(argv[1]);
  s.nx = std::atoi(argv[2]);
  s.periodic_x = std::atoi(argv[3]);
  s.friction = std::atof(argv[4]);
  if (argc > 9) s.ny = std::atoi(argv[9]);
  if (argc > 10) s.restitution = std::atof(argv[10]);
  const double f = std::atof(argv[5]);
  const double tavg = argc > 6 ? std::atof(argv[6]) : 0.3;
  const int pf = argc > 7 ? std::atoi(argv[7]) : 1;
  s.pressure_force = pf == 1 ? coupling::ParticlePressureForce::k30_effective_buoyancy
                             : coupling::ParticlePressureForce::resolved_gradient;
  s.kernel = (argc > 8 && std::atoi(argv[8])) ? coupling::MappingKernel::cloud_in_cell
                                              : coupling::MappingKernel::cell_centre;
  std::printf("pf %d kernel %d\n", pf, argc > 8 ? std::atoi(argv[8]) : 0);
  using B = SmallFluidBed;
  const double umf =
      coupling::wen_yu_minimum_fluidization_velocity(B::d, B::rho_p, {B::mu, B::rho_g}, B::g);
  auto t0c = std::chrono::steady_clock::now();
  SmallFluidBed bed = make_small_fluid_bed(s);
  const double W = bed.weight;
  // settled state: plate force
  std::printf("settled: plate/W %.4f walls/W %.4f\n", bed.wall_force_y(0) / W,
              bed.all_walls_force_y() / W);
  bed.set_inlet(f * umf);
  const double t0 = bed.coupler->time();
  double sdp = 0, sF = 0, splate = 0, swalls = 0, slid = 0, sclamp = 0, sontop = 0, seps1 = 0,
         sy = 0;
  int cnt = 0;
  std::vector<double> rowF(s.ny, 0), rowW(s.ny, 0), rowP(s.ny, 0);
  double P0 = 0;
  auto mom = [&] {
    double p = 0;
    const auto& pp = bed.dem->particles();
    for (std::size_t i = 0; i < pp.size(); ++i) p += pp.mass[i] * pp.velocity[i].y();
    return p;
  };
  while (bed.coupler->time() < t0 + 0.1 + tavg - 1e-9) {
    bed.coupler->step();
    if (bed.coupler->time() > t0 + 0.1) {
      if (cnt == 0) P0 = mom();
      sdp += bed.pressure_drop();
      sF += bed.coupler->balance().total_particle_force().y();
      splate += bed.wall_force_y(0);
      slid += bed.wall_force_y(1);
      swalls += bed.all_walls_force_y();
      sclamp += bed.coupler->voidage().clamped_cells;
      int on = 0;
      double ym = 0;
      const auto& pp = bed.dem->particles();
      for (std::size_t i = 0; i < pp.size(); ++i) {
        if (bed.dem->wall_force(0, i).overlap > 0) ++on;
        ym += pp.position[i].y();
      }
      sontop += on;
      sy += ym / pp.size();
      double e = 0;
      for (int i = 0; i < s.nx; ++i) e += bed.coupler->voidage().voidage[bed.gas->grid.cell(i, 1)];
      seps1 += e / s.nx;
      for (std::size_t i = 0; i < pp.size(); ++i) {
        int j = int(pp.position[i].y() / B::cell);
        if (j < 0 || j >= s.ny) continue;
        rowF[j] += bed.coupler->fluid_force(i).y();
        rowW[j] += pp.mass[i] * B::g;
        rowP[j] += bed.dem->wall_force(0, i).force.y();
      }
      ++cnt;
    }
  }
  const double T = bed.coupler->time() - t0 - 0.1;
  const double dmom = (mom() - P0) / T;
  double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0c).count();
  std::printf(
      "N=%d nx=%d per=%d mu=%.2f U=%.2f umf (%.3f m/s): dPA/W %.4f F/W %.4f plate/W %.4f lid/W "
      "%.4f side/W %.4f dmom/W %.4f sum %.4f | onplate %.1f clamp %.2f eps_row1 %.3f ymean %.2f mm "
      "| %.1f s\n",
      s.particles, s.nx, s.periodic_x, s.friction, f, f * umf, sdp / cnt * bed.area() / W,
      sF / cnt / W, splate / cnt / W, slid / cnt / W, (swalls - splate - slid) / cnt / W, dmom / W,
      (sF + swalls) / cnt / W - dmom / W, sontop / cnt, sclamp / cnt, seps1 / cnt, sy / cnt * 1e3,
      secs);
  for (int j = 1; j < s.ny; ++j)
    if (rowW[j] > 0)
      std::printf("row %d: share of W %.3f  F/W_row %.3f  plate/W_row %.3f\n", j, rowW[j] / cnt / W,
                  rowF[j] / rowW[j], rowP[j] / rowW[j]);
  // per-row voidage at the end
  for (int j = 1; j < s.ny; ++j) {
    std::printf("row %d:", j);
    for (int i = 0; i < s.nx; ++i)
      std::printf(" %.3f", bed.coupler->voidage().voidage[bed.gas->grid.cell(i, j)]);
    std::printf("\n");
  }
}
