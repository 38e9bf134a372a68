#pragma once
// The vehicle solver's time history as CSV: t, every coordinate with its rate and
// acceleration, and every element's force. Written to a temporary and renamed at the end,
// so a failed run leaves no partial file.
#include <fstream>
#include <string>

#include "vehicle_model.h"

namespace bumpwave {

class TimeHistoryFile {
 public:
  TimeHistoryFile(const std::string& path, const VehicleModel& model);
  ~TimeHistoryFile();  // removes the temporary unless commit() ran
  void write(double t, const Workspace& ws);
  void commit();

 private:
  std::string path_, temporary_;
  std::ofstream out_;
  bool committed_ = false;
};

}  // namespace bumpwave
