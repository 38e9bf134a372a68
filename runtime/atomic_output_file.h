#pragma once
// An output file that appears only when complete: written to a temporary beside it and
// renamed by commit(); destroyed without commit(), or on SIGINT or SIGTERM, it leaves nothing
// behind; the temporaries of a run killed outright are removed by the next one.
#include <fstream>
#include <string>

namespace bumpwave {

class AtomicOutputFile {
 public:
  explicit AtomicOutputFile(std::string path);
  ~AtomicOutputFile();
  AtomicOutputFile(const AtomicOutputFile&) = delete;
  AtomicOutputFile& operator=(const AtomicOutputFile&) = delete;

  std::ofstream& stream() { return stream_; }
  void commit();  // throws std::runtime_error naming the file if it could not be written

 private:
  std::string path_, temporary_;
  std::ofstream stream_;
  bool committed_ = false;
  int slot_ = -1;  // in the signal handler's list
};

}  // namespace bumpwave
