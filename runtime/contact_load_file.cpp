#include "contact_load_file.h"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>
#include <stdexcept>

namespace bumpwave {

std::vector<std::pair<std::string, const TyreContact*>> ContactLoadFile::tyres(
    const VehicleModel& model) {
  std::vector<std::pair<std::string, const TyreContact*>> found;
  for (const auto& e : model.elements)
    if (const auto* tyre = dynamic_cast<const TyreContact*>(e.get()))
      found.emplace_back(e->name(), tyre);
  return found;
}

void ContactLoadFile::open(Output& o, const std::string& path) {
  o.path = path;
  o.temporary = path + ".tmp" + std::to_string(::getpid());
  o.stream.open(o.temporary);
  if (!o.stream) throw std::runtime_error(fmt::format("{}: cannot write", path));
}

ContactLoadFile::ContactLoadFile(const std::string& path, const std::string& pressures_path,
                                 const VehicleModel& model, const LoadFileHeader& header)
    : tyres_(tyres(model)) {
  if (tyres_.empty())
    throw std::invalid_argument(
        "--loads: this vehicle has no tyre that reports its contact (use the Fromm tyre)");
  open(loads_, path);
  loads_.stream << "# bumpwave load file, format 1 (docs/load-format.md)\n";
  for (const auto& line : header.lines) loads_.stream << "# " << line << "\n";
  loads_.stream
      << "# units: t [s], x y [m] contact centre in ground axes, fz fx fy [N] forces on the road"
         " in ground axes (fz > 0 presses down), a b [m] contact half-length and half-width\n";
  loads_.stream << "t,wheel,x,y,fz,fx,fy,a,b\n";
  if (!pressures_path.empty()) {
    open(pressures_, pressures_path);
    pressures_.stream
        << "# bumpwave contact pressure profiles: the load of each spoke in contact\n";
    pressures_.stream << "# units: t [s], x y [m] where the spoke meets the road, load [N]\n";
    pressures_.stream << "t,wheel,x,y,load\n";
  }
}

ContactLoadFile::~ContactLoadFile() {
  if (committed_) return;
  for (Output* o : {&loads_, &pressures_})
    if (!o->temporary.empty()) o->stream.close(), std::remove(o->temporary.c_str());
}

void ContactLoadFile::write(double t, const Workspace& ws) {
  for (const auto& [name, tyre] : tyres_) {
    const ContactPatch p = tyre->contact(ws.kinematics, t);
    const Eigen::Vector3d F = p.force_on_road;
    loads_.stream << fmt::format("{:.6f},{},{:.6f},{:.6f},{:.3f},{:.3f},{:.3f},{:.5f},{:.5f}\n", t,
                                 name, p.centre.x(), p.centre.y(), -F.z(), F.x(), F.y(),
                                 p.half_length, p.half_width);
    if (pressures_.temporary.empty()) continue;
    for (std::size_t i = 0; i < p.x.size(); ++i)
      pressures_.stream << fmt::format("{:.6f},{},{:.6f},{:.6f},{:.3f}\n", t, name, p.x[i],
                                       p.centre.y(), p.load[i]);
  }
}

void ContactLoadFile::commit() {
  for (Output* o : {&loads_, &pressures_}) {
    if (o->temporary.empty()) continue;
    o->stream.close();
    if (!o->stream || std::rename(o->temporary.c_str(), o->path.c_str()) != 0)
      throw std::runtime_error(fmt::format("{}: cannot write", o->path));
  }
  committed_ = true;
}

}  // namespace bumpwave
