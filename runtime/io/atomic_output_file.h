#pragma once
// An output file that appears only when complete: written to a temporary beside it and
// renamed by commit(); destroyed without commit(), or on SIGINT or SIGTERM, it leaves nothing
// behind; the temporaries of a run killed outright are removed by the next one.
#include <fstream>
#include <string>
#include <vector>

namespace bumpwave {

class AtomicOutputFile {
 public:
  explicit AtomicOutputFile(std::string path);
  ~AtomicOutputFile();
  AtomicOutputFile(const AtomicOutputFile&) = delete;
  AtomicOutputFile& operator=(const AtomicOutputFile&) = delete;

  std::ofstream& stream() { return stream_; }
  void commit();  // throws std::runtime_error naming the file if it could not be written
  // commit() in two steps, for commit_together: close and check, then rename into place.
  void finish();
  void publish();
  const std::string& path() const { return path_; }
  const std::string& temporary() const { return temporary_; }

 private:
  std::string path_, temporary_;
  std::ofstream stream_;
  bool committed_ = false;
  int slot_ = -1;  // in the signal handler's list
};

// A run's outputs as one unit: every file finished (written and closed) before any is
// renamed, so a full disk or a write error leaves all the earlier files as they were; the
// renames run with SIGINT and SIGTERM held back, so a signal cannot split the set; against
// SIGKILL, a journal of the renames beside each file (TARGET.commitPID) lets the next run that
// writes any of them complete the set.
void commit_together(const std::vector<AtomicOutputFile*>& files);

}  // namespace bumpwave
