// mbsgen: vehicle model file -> symbolic kinematics (GiNaC) -> deterministic C++.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <iostream>

#include "cpp_emitter.h"
#include "model_parser.h"
#include "output_files.h"
#include "symbolic_model.h"

namespace {

struct Options {
  std::string model_file, out_dir;
  bool check = false, stats = false;
};

void print_stats(const mbsgen::Model& model, const mbsgen::GeneratedFiles& files, double seconds) {
  int free = 0, prescribed = 0, locked = 0, points = 0;
  for (const auto& c : model.coordinates)
    (c.kind == mbsgen::CoordinateKind::free         ? free
     : c.kind == mbsgen::CoordinateKind::prescribed ? prescribed
                                                    : locked)++;
  for (const auto& b : model.bodies) points += static_cast<int>(b.points.size());
  const auto& k = files.kinematics;
  fmt::print("model            {}\n", model.name);
  fmt::print("bodies           {}\n", model.bodies.size());
  fmt::print("points           {}\n", points);
  fmt::print("coordinates      {} ({} free, {} prescribed, {} locked)\n", model.coordinates.size(),
             free, prescribed, locked);
  fmt::print("parameters       {}\n", model.parameters.size());
  fmt::print("operations       {:.0f} before CSE, {} after CSE ({} temporaries)\n",
             k.operations_before_cse, k.operations_after_cse, k.temporaries);
  fmt::print("mass properties  {} operations\n", files.mass_properties.operations_after_cse);
  fmt::print("generation time  {:.3f} s\n", seconds);
}

int run(const Options& options) {
  const auto start = std::chrono::steady_clock::now();
  const mbsgen::Model model = mbsgen::parse_model_file(options.model_file);
  const mbsgen::SymbolicModel symbolic(model);
  const mbsgen::GeneratedFiles files = mbsgen::emit_cpp(model, mbsgen::derive_model(symbolic));
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::vector<mbsgen::OutputFile> outputs{{files.header_name, files.header},
                                                {files.source_name, files.source}};
  if (options.stats) print_stats(model, files, seconds);
  if (options.out_dir.empty()) return 0;
  if (options.check) {
    const std::string diff = mbsgen::difference_from(options.out_dir, outputs);
    if (diff.empty()) return 0;
    std::cout << diff;
    std::cerr << fmt::format(
        "mbsgen: {} is not what {} generates; regenerate with: mbsgen {} --out {}\n",
        options.out_dir, options.model_file, options.model_file, options.out_dir);
    return 1;
  }
  mbsgen::write_atomically(options.out_dir, outputs);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  CLI::App app{"mbsgen: generates C++ kinematics of a multibody model (docs/model-format.md)"};
  app.set_version_flag("--version", "mbsgen (Bumpwave " BUMPWAVE_VERSION ")");
  app.add_option("model", options.model_file, "model file (.mbs)")->required();
  app.add_option("--out", options.out_dir, "directory for the generated header and source");
  app.add_flag(
      "--check", options.check,
      "write nothing; exit 1 with a unified diff when --out is not what the model generates");
  app.add_flag("--stats", options.stats,
               "print bodies, coordinates, operation counts and generation time");
  CLI11_PARSE(app, argc, argv);
  if (options.out_dir.empty() && !options.stats) {
    std::cerr << "mbsgen: nothing to do: give --out DIR and/or --stats\n";
    return 2;
  }
  try {
    return run(options);
  } catch (const mbsgen::ModelError& e) {
    std::cerr << e.what() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "mbsgen: error: " << e.what() << "\n";
  }
  return 1;
}
