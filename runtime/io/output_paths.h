#pragma once
// Where a program will write, checked before any work, so that a run of minutes does not end
// in "cannot write" and a failure never leaves a half-written file. Each throws
// std::invalid_argument naming the option and the path.
#include <string>

namespace bumpwave {

// An output file: not a folder, in a folder that exists and can be written in.
void check_output_file(const std::string& option, const std::string& path);
// An output folder: made if missing, and one this process can write in.
void check_output_folder(const std::string& option, const std::string& folder);

}  // namespace bumpwave
