#pragma once
// Writing generated files so that a failure never leaves a half-written one (write to a
// temporary, then rename), and comparing them with what is on disk for --check.
#include <string>
#include <vector>

namespace mbsgen {

struct OutputFile {
  std::string name;  // within the output directory
  std::string text;
};

void write_atomically(const std::string& directory, const std::vector<OutputFile>& files);

// Returns a unified diff of each file that differs from `directory` (empty: all current).
std::string difference_from(const std::string& directory, const std::vector<OutputFile>& files);

}  // namespace mbsgen
