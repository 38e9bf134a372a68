#include "output_files.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace mbsgen {
namespace fs = std::filesystem;

namespace {

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_file(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

std::string quote_for_shell(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

void write_atomically(const std::string& directory, const std::vector<OutputFile>& files) {
  fs::create_directories(directory);
  std::vector<std::pair<fs::path, fs::path>> staged;
  try {
    for (const auto& f : files) {
      const fs::path final_path = fs::path(directory) / f.name;
      const fs::path temp =
          fs::path(directory) / ("." + f.name + ".tmp" + std::to_string(::getpid()));
      staged.emplace_back(temp, final_path);
      write_file(temp, f.text);
    }
  } catch (...) {
    for (const auto& [temp, final_path] : staged) fs::remove(temp);
    throw;
  }
  for (const auto& [temp, final_path] : staged) fs::rename(temp, final_path);
}

std::string difference_from(const std::string& directory, const std::vector<OutputFile>& files) {
  std::string report;
  for (const auto& f : files) {
    const fs::path on_disk = fs::path(directory) / f.name;
    if (fs::exists(on_disk) && read_file(on_disk) == f.text) continue;
    // Differences are rare and for a person to read: let diff(1) format them.
    const fs::path expected =
        fs::temp_directory_path() / ("mbsgen-" + std::to_string(::getpid()) + "-" + f.name);
    write_file(expected, f.text);
    const std::string existing = fs::exists(on_disk) ? on_disk.string() : "/dev/null";
    const std::string command = "diff -u --label " + quote_for_shell(on_disk.string()) +
                                " --label " + quote_for_shell(on_disk.string() + " (regenerated)") +
                                " " + quote_for_shell(existing) + " " +
                                quote_for_shell(expected.string()) + " 2>&1";
    std::string diff;
    if (FILE* pipe = ::popen(command.c_str(), "r")) {
      char buffer[4096];
      std::size_t n;
      while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) diff.append(buffer, n);
      ::pclose(pipe);
    }
    fs::remove(expected);
    report += diff.empty() ? on_disk.string() + " differs from what the model generates\n" : diff;
  }
  return report;
}

}  // namespace mbsgen
