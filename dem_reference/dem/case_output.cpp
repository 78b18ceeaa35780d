// Output files of aspi-dem runs: atomic writes, VTU snapshots and the .pvd collection.
#include "dem/case_output.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace aspi::dem {

namespace fs = std::filesystem;

/// Writes text to path through a temporary name, so an interrupted run leaves no half file.
void write_atomic(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary);
    f << text;
    if (!f) throw std::runtime_error("cannot write " + tmp.string());
  }
  fs::rename(tmp, path);
}

std::string vtu(const Simulation& sim) {
  const Particles& P = sim.particles;
  std::ostringstream o;
  o.precision(9);
  o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\">\n"
       "<UnstructuredGrid><Piece NumberOfPoints=\""
    << P.size()
    << "\" NumberOfCells=\"0\">\n<Points><DataArray type=\"Float64\" "
       "NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const Vec3& x : P.x) o << x.x << ' ' << x.y << ' ' << x.z << '\n';
  o << "</DataArray></Points>\n<PointData Scalars=\"radius\">\n"
       "<DataArray type=\"Float64\" Name=\"radius\" format=\"ascii\">\n";
  for (double r : P.r) o << r << '\n';
  o << "</DataArray>\n<DataArray type=\"Float64\" Name=\"velocity\" NumberOfComponents=\"3\" "
       "format=\"ascii\">\n";
  for (const Vec3& v : P.v) o << v.x << ' ' << v.y << ' ' << v.z << '\n';
  o << "</DataArray>\n<DataArray type=\"Int32\" Name=\"clump\" format=\"ascii\">\n";
  for (int c : P.clump) o << c << '\n';
  o << "</DataArray>\n</PointData>\n<Cells><DataArray type=\"Int32\" Name=\"connectivity\" "
       "format=\"ascii\"></DataArray><DataArray type=\"Int32\" Name=\"offsets\" "
       "format=\"ascii\"></DataArray><DataArray type=\"UInt8\" Name=\"types\" "
       "format=\"ascii\"></DataArray></Cells>\n</Piece></UnstructuredGrid></VTKFile>\n";
  return o.str();
}

void write_snapshot(const fs::path& dir, const Simulation& sim) {
  char name[64];
  std::snprintf(name, sizeof name, "particles_%09ld.vtu", sim.steps());
  write_atomic(dir / "snapshots" / name, vtu(sim));
}

void write_pvd(const fs::path& dir) {
  std::ostringstream p;
  p << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir / "snapshots"))
    if (e.path().extension() == ".vtu") files.push_back(e.path().filename());
  std::sort(files.begin(), files.end());
  for (const auto& f : files)
    p << "<DataSet timestep=\"" << std::stol(f.stem().string().substr(10)) << "\" file=\"snapshots/"
      << f.string() << "\"/>\n";
  p << "</Collection>\n</VTKFile>\n";
  write_atomic(dir / "particles.pvd", p.str());
}

}  // namespace aspi::dem
