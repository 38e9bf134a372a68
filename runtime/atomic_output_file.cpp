#include "atomic_output_file.h"

#include <unistd.h>

#include <cstdio>
#include <stdexcept>

namespace bumpwave {

AtomicOutputFile::AtomicOutputFile(std::string path)
    : path_(std::move(path)), temporary_(path_ + ".tmp" + std::to_string(::getpid())) {
  stream_.open(temporary_);
  if (!stream_) throw std::runtime_error(path_ + ": cannot write");
}

AtomicOutputFile::~AtomicOutputFile() {
  if (committed_) return;
  stream_.close();
  std::remove(temporary_.c_str());
}

void AtomicOutputFile::commit() {
  stream_.close();
  if (!stream_ || std::rename(temporary_.c_str(), path_.c_str()) != 0)
    throw std::runtime_error(path_ + ": cannot write");
  committed_ = true;
}

}  // namespace bumpwave
