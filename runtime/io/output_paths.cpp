#include "io/output_paths.h"

#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace bumpwave {

namespace fs = std::filesystem;

void check_output_file(const std::string& option, const std::string& path) {
  std::error_code e;
  if (fs::is_directory(path, e))
    throw std::invalid_argument(fmt::format("{} {}: is a directory", option, path));
  const fs::path folder = fs::absolute(path).parent_path();
  if (!fs::is_directory(folder, e))
    throw std::invalid_argument(
        fmt::format("{} {}: the folder {} does not exist", option, path, folder.string()));
  if (::access(folder.c_str(), W_OK) != 0)
    throw std::invalid_argument(fmt::format("{} {}: cannot write in {}: {}", option, path,
                                            folder.string(), std::strerror(errno)));
}

void check_output_folder(const std::string& option, const std::string& folder) {
  std::error_code error;
  fs::create_directories(folder, error);
  if (error || !fs::is_directory(folder))
    throw std::invalid_argument(
        fmt::format("{} {}: not a usable folder ({})", option, folder,
                    error ? error.message() : std::string("not a directory")));
  const fs::path probe = fs::path(folder) / ".write-test";
  std::ofstream out(probe);
  if (!(out << "ok"))
    throw std::invalid_argument(
        fmt::format("{} {}: cannot write there ({})", option, folder, std::strerror(errno)));
  out.close();
  fs::remove(probe, error);
}

}  // namespace bumpwave
