#pragma once
// Snapshots of the ground surface for ParaView: every `interval` seconds a VTU file of the
// surface faces with the displacement and velocity at their nodes, and a PVD collection
// that lists them with their times (open surface.pvd in ParaView to play them). Each file
// appears complete or not at all.
#include <string>
#include <vector>

#include "mesh/case_matrix.h"
#include "mesh/hemisphere_mesh.h"

namespace soil {

class SurfaceSnapshots {
 public:
  SurfaceSnapshots(const HexMesh& mesh, std::string directory, double interval);
  // Writes a snapshot of load case `column` when one is due at time t.
  void record(double t, const CaseMatrix& u, const CaseMatrix& v, Eigen::Index column);
  // The same in steps, for several processes: due, the surface nodes' values (displacement
  // then velocity, 3 per node, in nodes() order), and the file from them (on the root).
  bool due(double t) const { return t + 1e-12 >= next_; }
  std::vector<double> values(const CaseMatrix& u, const CaseMatrix& v, Eigen::Index column) const;
  void write(double t, const std::vector<double>& values);
  void skip() { next_ += interval_; }  // a process that does not write
  const std::vector<int>& nodes() const { return nodes_; }
  void finish() const;  // surface.pvd

 private:
  std::vector<int> nodes_;                  // surface nodes, in the order written
  std::vector<Eigen::Vector3d> positions_;  // theirs
  std::vector<std::array<int, 4>> quads_;   // faces by index into nodes_
  std::string directory_;
  double interval_, next_ = 0;
  std::vector<std::pair<double, std::string>> written_;
};

}  // namespace soil
