#include "time_history_file.h"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>
#include <stdexcept>

namespace bumpwave {

TimeHistoryFile::TimeHistoryFile(const std::string& path, const VehicleModel& model)
    : path_(path), temporary_(path + ".tmp" + std::to_string(::getpid())) {
  out_.open(temporary_);
  if (!out_) throw std::runtime_error(fmt::format("{}: cannot write", path));
  std::string header = "t";
  for (const auto& c : model.definition->coordinates)
    header += fmt::format(",{0},{0}_d,{0}_dd", c.name);
  for (const auto& e : model.elements) header += "," + e->name() + "_force";
  out_ << header << "\n";
}

TimeHistoryFile::~TimeHistoryFile() {
  if (!committed_) {
    out_.close();
    std::remove(temporary_.c_str());
  }
}

void TimeHistoryFile::write(double t, const Workspace& ws) {
  const Kinematics& k = ws.kinematics;
  std::string row = fmt::format("{:.6f}", t);
  for (Eigen::Index i = 0; i < k.q.size(); ++i)
    row += fmt::format(",{:.9g},{:.9g},{:.9g}", k.q[i], k.qd[i], k.qdd[i]);
  for (const auto& o : ws.outputs) row += fmt::format(",{:.9g}", o.force);
  out_ << row << "\n";
}

void TimeHistoryFile::commit() {
  out_.close();
  if (!out_ || std::rename(temporary_.c_str(), path_.c_str()) != 0)
    throw std::runtime_error(fmt::format("{}: cannot write", path_));
  committed_ = true;
}

}  // namespace bumpwave
