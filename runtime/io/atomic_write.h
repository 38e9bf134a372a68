#pragma once
// soilfe's output files appear complete or not at all, by the writer every program uses
// (runtime/atomic_output_file.h): a temporary beside the target, renamed when complete; on
// failure the temporary is removed and the error names the file and the system's reason.
#include <filesystem>
#include <string>

namespace bumpwave {

void write_atomically(const std::filesystem::path& path, const std::string& text);

}  // namespace bumpwave
