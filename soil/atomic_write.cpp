#include "atomic_write.h"

#include "atomic_output_file.h"

namespace soil {

void write_atomically(const std::filesystem::path& path, const std::string& text) {
  bumpwave::AtomicOutputFile file(path.string());
  file.stream() << text;
  file.commit();
}

}  // namespace soil
