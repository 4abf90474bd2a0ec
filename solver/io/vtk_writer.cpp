// Legacy VTK particle snapshots (see vtk_writer.hpp).
#include "solver/io/vtk_writer.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <fstream>

#include "common/error.hpp"

namespace fbvv::io {

void write_vtk_snapshot(const ParticleSnapshot& s, const std::filesystem::path& file) {
  const auto tmp = file.string() + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out) throw InputError("cannot write snapshot file " + tmp);
    const std::size_t n = s.position.size();
    out << "# vtk DataFile Version 3.0\n"
        << fmt::format("fbvv particles t = {:.9g} s\n", s.time) << "ASCII\nDATASET POLYDATA\n"
        << "POINTS " << n << " double\n";
    for (const auto& x : s.position) out << fmt::format("{:.9g} {:.9g} {:.9g}\n", x[0], x[1], x[2]);
    out << "VERTICES " << n << ' ' << 2 * n << '\n';
    for (std::size_t i = 0; i < n; ++i) out << "1 " << i << '\n';
    out << "POINT_DATA " << n << "\nSCALARS radius double 1\nLOOKUP_TABLE default\n";
    for (double r : s.radius) out << fmt::format("{:.9g}\n", r);
    out << "SCALARS id int 1\nLOOKUP_TABLE default\n";
    for (unsigned id : s.id) out << id << '\n';
    if (s.label.size() == n) {
      out << "SCALARS " << s.label_name << " int 1\nLOOKUP_TABLE default\n";
      for (int l : s.label) out << l << '\n';
    }
    out << "VECTORS velocity double\n";
    for (const auto& v : s.velocity) out << fmt::format("{:.9g} {:.9g} {:.9g}\n", v[0], v[1], v[2]);
    out << "VECTORS angular_velocity double\n";
    for (const auto& w : s.angular_velocity)
      out << fmt::format("{:.9g} {:.9g} {:.9g}\n", w[0], w[1], w[2]);
    if (!out) throw InputError("error while writing snapshot file " + tmp);
  }
  std::filesystem::rename(tmp, file);
}

}  // namespace fbvv::io
