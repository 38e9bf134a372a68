#include "atomic_write.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace soil {

void write_atomically(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path temporary = path.string() + ".tmp" + std::to_string(::getpid());
  std::ofstream out(temporary);
  out << text;
  out.close();
  if (!out) {
    const std::string reason = std::strerror(errno);
    std::error_code error;
    std::filesystem::remove(temporary, error);
    throw std::runtime_error(path.string() + ": cannot write: " + reason);
  }
  std::filesystem::rename(temporary, path);
}

}  // namespace soil
