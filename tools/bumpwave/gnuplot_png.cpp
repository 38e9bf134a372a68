#include "gnuplot_png.h"

#include <fmt/format.h>

#include <fstream>

#include "processes.h"

namespace bumpwave::driver {

namespace fs = std::filesystem;

void plot_png(const fs::path& png, const std::string& commands,
              const std::vector<fs::path>& data_files) {
  std::string name = ".";  // (appended: GCC 12 warns falsely on "." + string + ".gp")
  name += png.stem().string();
  name += ".gp";
  const fs::path script = png.parent_path() / name;
  std::ofstream(script) << fmt::format(
      "set terminal pngcairo size 900,560 font ',10'\nset output '{}.tmp'\n{}", png.string(),
      commands);
  const int status = run(Command({"gnuplot", script.string()}));
  for (const fs::path& d : data_files) fs::remove(d);
  fs::remove(script);
  if (status != 0) throw CommandFailed("gnuplot failed to plot " + png.string());
  fs::rename(png.string() + ".tmp", png);
}

}  // namespace bumpwave::driver
