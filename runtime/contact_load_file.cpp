#include "contact_load_file.h"

#include <fmt/format.h>

#include <stdexcept>

#include "io/load_format.h"

namespace bumpwave {

std::vector<std::pair<std::string, const TyreContact*>> ContactLoadFile::tyres(
    const VehicleModel& model) {
  std::vector<std::pair<std::string, const TyreContact*>> found;
  for (const auto& e : model.elements)
    if (const auto* tyre = dynamic_cast<const TyreContact*>(e.get()))
      found.emplace_back(e->name(), tyre);
  return found;
}

namespace {

// The load file's path, once it is clear that there is something to write into it.
const std::string& path_for(const std::vector<std::pair<std::string, const TyreContact*>>& tyres,
                            const std::string& path) {
  if (tyres.empty())
    throw std::invalid_argument(
        "--loads: this vehicle has no tyre that reports its contact (use the Fromm tyre)");
  return path;
}

}  // namespace

ContactLoadFile::ContactLoadFile(const std::string& path, const std::string& pressures_path,
                                 const VehicleModel& model, const LoadFileHeader& header)
    : tyres_(tyres(model)), loads_(path_for(tyres_, path)) {
  std::ofstream& out = loads_.stream();
  out << "# " << load_format::tag << load_format::version << " (docs/load-format.md)\n";
  out << "# written by Bumpwave " BUMPWAVE_VERSION "\n";
  for (const auto& line : header.lines) out << "# " << line << "\n";
  out << "# units: " << load_format::units << "\n";
  for (std::size_t i = 0; i < load_format::columns.size(); ++i)
    out << (i ? "," : "") << load_format::columns[i];
  out << "\n";
  if (!pressures_path.empty()) {
    pressures_ = std::make_unique<AtomicOutputFile>(pressures_path);
    pressures_->stream()
        << "# bumpwave contact pressure profiles: the load of each spoke in contact\n"
        << "# units: t [s], x y [m] where the spoke meets the road, load [N]\n"
        << "t,wheel,x,y,load\n";
  }
}

void ContactLoadFile::write(double t, const Workspace& ws) {
  for (const auto& [name, tyre] : tyres_) {
    const ContactPatch p = tyre->contact(ws.kinematics, t);
    const Eigen::Vector3d F = p.force_on_road;
    loads_.stream() << fmt::format("{:.6f},{},{:.6f},{:.6f},{:.3f},{:.3f},{:.3f},{:.5f},{:.5f}\n",
                                   t, name, p.centre.x(), p.centre.y(), -F.z(), F.x(), F.y(),
                                   p.half_length, p.half_width);
    if (!pressures_) continue;
    for (std::size_t i = 0; i < p.x.size(); ++i)
      pressures_->stream() << fmt::format("{:.6f},{},{:.6f},{:.6f},{:.3f}\n", t, name, p.x[i],
                                          p.centre.y(), p.load[i]);
  }
}

void ContactLoadFile::commit() {
  commit_together(files());
}

std::vector<AtomicOutputFile*> ContactLoadFile::files() {
  std::vector<AtomicOutputFile*> f{&loads_};
  if (pressures_) f.push_back(pressures_.get());
  return f;
}

}  // namespace bumpwave
