#pragma once
// The load file, the interface between the vehicle step and soilfe (docs/load-format.md):
// per output sample and tyre, the contact centre, the forces on the road in ground axes
// and the contact half-length and half-width. Optionally a companion file with the
// discretised pressure along each patch. Each complete or absent (AtomicOutputFile).
#include <memory>
#include <string>
#include <vector>

#include "elements/tyre_contact.h"
#include "io/atomic_output_file.h"
#include "vehicle_model.h"

namespace bumpwave {

struct LoadFileHeader {
  std::vector<std::string> lines;  // "key: value", written as comments
};

class ContactLoadFile {
 public:
  ContactLoadFile(const std::string& path, const std::string& pressures_path,
                  const VehicleModel& model, const LoadFileHeader& header);
  void write(double t, const Workspace& ws);
  void commit();
  std::vector<AtomicOutputFile*> files();  // the load file and its companion, for commit_together

  static std::vector<std::pair<std::string, const TyreContact*>> tyres(const VehicleModel& model);

 private:
  std::vector<std::pair<std::string, const TyreContact*>> tyres_;
  AtomicOutputFile loads_;
  std::unique_ptr<AtomicOutputFile> pressures_;
};

}  // namespace bumpwave
