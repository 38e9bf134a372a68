#include "time_history_file.h"

#include <fmt/format.h>

namespace bumpwave {

TimeHistoryFile::TimeHistoryFile(const std::string& path, const VehicleModel& model) : file_(path) {
  std::string header = "t";
  for (const auto& c : model.definition->coordinates)
    header += fmt::format(",{0},{0}_d,{0}_dd", c.name);
  for (const auto& e : model.elements) header += "," + e->name() + "_force";
  file_.stream() << header << "\n";
}

void TimeHistoryFile::write(double t, const Workspace& ws) {
  const Kinematics& k = ws.kinematics;
  std::string row = fmt::format("{:.6f}", t);
  for (Eigen::Index i = 0; i < k.q.size(); ++i)
    row += fmt::format(",{:.9g},{:.9g},{:.9g}", k.q[i], k.qd[i], k.qdd[i]);
  for (const auto& o : ws.outputs) row += fmt::format(",{:.9g}", o.force);
  file_.stream() << row << "\n";
}

}  // namespace bumpwave
