#include "io/atomic_write.h"

#include "io/atomic_output_file.h"

namespace bumpwave {

void write_atomically(const std::filesystem::path& path, const std::string& text) {
  bumpwave::AtomicOutputFile file(path.string());
  file.stream() << text;
  file.commit();
}

}  // namespace bumpwave
