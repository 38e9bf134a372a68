#pragma once
// The vehicle solver's time history as CSV: t, every coordinate with its rate and
// acceleration, and every element's force. Complete or absent: see AtomicOutputFile.
#include <string>

#include "io/atomic_output_file.h"
#include "vehicle_model.h"

namespace bumpwave {

class TimeHistoryFile {
 public:
  TimeHistoryFile(const std::string& path, const VehicleModel& model);
  void write(double t, const Workspace& ws);
  void commit() { file_.commit(); }
  AtomicOutputFile& file() { return file_; }

 private:
  AtomicOutputFile file_;
};

}  // namespace bumpwave
