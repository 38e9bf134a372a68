// Reads a load file (docs/load-format.md) and writes, for plotting, the axle loads (the sum
// over each axle's tyres, as the header's "axles:" line groups them, else by the wheel
// name's first word) against time, and the
// amplitude spectrum of their dynamic part (load minus its value at t = 0), as in the
// reference study's Figs. 4-5. Usage: axle_loads LOADS.csv HISTORY.csv SPECTRUM.csv
#include <fmt/format.h>

#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "io/csv_file.h"
#include "io/spectra.h"

int main(int argc, char** argv) {
  if (argc == 2 && std::string(argv[1]) == "--version")
    return std::cout << "axle_loads (Bumpwave " BUMPWAVE_VERSION ")\n", 0;
  if (argc == 2 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h"))
    return std::cout << "usage: axle_loads LOADS.csv HISTORY.csv SPECTRUM.csv\n", 0;
  if (argc != 4) {
    std::cerr << "usage: axle_loads LOADS.csv HISTORY.csv SPECTRUM.csv\n";
    return 2;
  }
  std::vector<double> times;
  std::map<std::string, std::vector<double>> axles;  // axle -> load per sample
  std::map<std::string, std::string> axle_of;        // tyre -> axle, from the header
  auto comment = [&](const std::string& text, int) {
    if (!text.starts_with(" axles: ")) return;
    std::stringstream groups(text.substr(8));
    std::string group;
    while (std::getline(groups, group, ';')) {
      std::stringstream words(group);
      std::string axle, equals, tyre;
      words >> axle >> equals;
      while (words >> tyre) axle_of[tyre] = axle;
    }
  };
  try {
    // The load format's columns by name (runtime/load_format.h: t, wheel, fz).
    bumpwave::CsvReader in(argv[1], "load file");
    while (in.next(comment)) {
      const std::size_t t = in.column("t"), wheel_column = in.column("wheel"), fz = in.column("fz");
      const double time = in.number(t);
      if (wheel_column >= in.fields().size()) in.fail("wheel: missing");
      const std::string& wheel = in.fields()[wheel_column];
      if (times.empty() || time > times.back()) times.push_back(time);
      const auto named = axle_of.find(wheel);
      auto& a = axles[named != axle_of.end() ? named->second : wheel.substr(0, wheel.find('_'))];
      a.resize(times.size(), 0.0);
      a.back() += in.number(fz);
    }
  } catch (const std::exception& e) {
    return std::cerr << "axle_loads: " << e.what() << "\n", 1;
  }
  if (times.size() < 4) return std::cerr << argv[1] << ": too few samples\n", 1;
  std::ofstream history(argv[2]), spectrum(argv[3]);
  history << "t";
  for (const auto& [name, loads] : axles) history << "," << name << "_kN";
  history << "\n";
  for (std::size_t i = 0; i < times.size(); ++i) {
    history << fmt::format("{:.4f}", times[i]);
    for (const auto& [name, loads] : axles) history << fmt::format(",{:.4f}", loads[i] / 1e3);
    history << "\n";
  }
  // Amplitude spectrum |F(f)| dt of the dynamic load up to 100 Hz, by the soil step's own
  // routine (direct Fourier sums at a fixed sample step).
  const double dt = times[1] - times[0], duration = dt * static_cast<double>(times.size());
  std::vector<double> frequencies;
  for (double f = 0; f <= 100.0; f += 0.5 / duration) frequencies.push_back(f);
  std::map<std::string, std::vector<double>> spectra;
  for (const auto& [name, loads] : axles) {
    std::vector<double> dynamic(loads.size());
    for (std::size_t i = 0; i < loads.size(); ++i) dynamic[i] = loads[i] - loads[0];
    spectra[name] = bumpwave::amplitude_spectrum(dynamic, dt, frequencies);
  }
  spectrum << "f_Hz";
  for (const auto& [name, loads] : axles) spectrum << "," << name << "_N_s";
  spectrum << "\n";
  for (std::size_t k = 0; k < frequencies.size(); ++k) {
    spectrum << fmt::format("{:.4f}", frequencies[k]);
    for (const auto& [name, values] : spectra) spectrum << fmt::format(",{:.6g}", values[k]);
    spectrum << "\n";
  }
  return 0;
}
