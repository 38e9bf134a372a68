#include "output/surface_snapshots.h"

#include <fmt/format.h>

#include <filesystem>
#include <map>
#include <stdexcept>

#include "io/atomic_write.h"

namespace soil {

using bumpwave::write_atomically;

SurfaceSnapshots::SurfaceSnapshots(const HexMesh& mesh, std::string directory, double interval)
    : directory_(std::move(directory)), interval_(interval) {
  if (!(interval > 0)) throw std::invalid_argument("snapshots: the interval must be positive");
  std::map<int, int> index;
  for (const SurfaceFace& f : mesh.surface) {
    std::array<int, 4> quad{};
    for (int c = 0; c < 4; ++c) {
      auto [it, added] = index.emplace(f.nodes[c], static_cast<int>(nodes_.size()));
      if (added) nodes_.push_back(f.nodes[c]), positions_.push_back(mesh.nodes[f.nodes[c]]);
      quad[c] = it->second;
    }
    quads_.push_back(quad);
  }
}

void SurfaceSnapshots::record(double t, const CaseMatrix& u, const CaseMatrix& v,
                              Eigen::Index column) {
  if (due(t)) write(t, values(u, v, column));
}

std::vector<double> SurfaceSnapshots::values(const CaseMatrix& u, const CaseMatrix& v,
                                             Eigen::Index column) const {
  std::vector<double> out;
  out.reserve(6 * nodes_.size());
  for (const CaseMatrix* field : {&u, &v})
    for (int n : nodes_)
      for (int c = 0; c < 3; ++c) out.push_back((*field)(3 * n + c, column));
  return out;
}

void SurfaceSnapshots::write(double t, const std::vector<double>& values) {
  next_ += interval_;
  std::filesystem::create_directories(directory_);
  fmt::memory_buffer b;
  auto out = std::back_inserter(b);
  fmt::format_to(out,
                 "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\">\n"
                 "<UnstructuredGrid>\n<Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n"
                 "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" "
                 "format=\"ascii\">\n",
                 nodes_.size(), quads_.size());
  for (const auto& p : positions_) fmt::format_to(out, "{} {} {}\n", p.x(), p.y(), p.z());
  fmt::format_to(out,
                 "</DataArray>\n</Points>\n<Cells>\n<DataArray type=\"Int32\" "
                 "Name=\"connectivity\" format=\"ascii\">\n");
  for (const auto& q : quads_) fmt::format_to(out, "{} {} {} {}\n", q[0], q[1], q[2], q[3]);
  fmt::format_to(out,
                 "</DataArray>\n<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">\n");
  for (std::size_t c = 1; c <= quads_.size(); ++c) fmt::format_to(out, "{}\n", 4 * c);
  fmt::format_to(out, "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n");
  for (std::size_t c = 0; c < quads_.size(); ++c) fmt::format_to(out, "9\n");  // VTK_QUAD
  fmt::format_to(out, "</DataArray>\n</Cells>\n<PointData Vectors=\"velocity\">\n");
  const std::size_t count = nodes_.size();
  for (std::size_t f = 0; f < 2; ++f) {
    fmt::format_to(out,
                   "<DataArray type=\"Float64\" Name=\"{}\" NumberOfComponents=\"3\" "
                   "format=\"ascii\">\n",
                   f == 0 ? "displacement" : "velocity");
    for (std::size_t i = 0; i < count; ++i) {
      const double* x = &values[3 * (f * count + i)];
      fmt::format_to(out, "{:.6e} {:.6e} {:.6e}\n", x[0], x[1], x[2]);
    }
    fmt::format_to(out, "</DataArray>\n");
  }
  fmt::format_to(out, "</PointData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n");
  const std::string name = fmt::format("surface_{:05d}.vtu", written_.size());
  write_atomically(std::filesystem::path(directory_) / name, fmt::to_string(b));
  written_.emplace_back(t, name);
}

void SurfaceSnapshots::finish() const {
  std::string pvd =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
  for (const auto& [t, name] : written_)
    pvd += fmt::format("<DataSet timestep=\"{:.6f}\" file=\"{}\"/>\n", t, name);
  pvd += "</Collection>\n</VTKFile>\n";
  write_atomically(std::filesystem::path(directory_) / "surface.pvd", pvd);
}

}  // namespace soil
