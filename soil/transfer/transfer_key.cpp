#include "transfer/transfer_key.h"

#include <fmt/format.h>

#include <cstdint>
#include <cstring>
#include <nlohmann/json.hpp>

#include "simulation/run_model.h"
#include "simulation/run_record.h"

namespace soil {
namespace {

std::uint64_t fnv1a(const void* data, std::size_t size, std::uint64_t hash) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < size; ++i) hash = (hash ^ bytes[i]) * 1099511628211ull;
  return hash;
}

}  // namespace

std::string transfer_key(const PreparedRun& p, const NodalMesh& mesh) {
  SimulationSummary described;  // what the record takes from a run, known before it steps
  described.damping = site_damping(p.run.site, p.run.max_frequency);
  described.absorbing_layer = p.layout.absorbing_layer;
  described.dofs = 3 * static_cast<int>(mesh.nodes.size());
  const nlohmann::json record = run_record(p, described);
  nlohmann::json what = {
      {"format", 1},
      {"site", record["site"]},
      {"damping", record["damping"]},
      {"resolution", record["resolution"]},
      {"mesh", record["mesh"]},
      {"border", record["border"]},
      {"layer_reflection", p.run.layer_reflection},
      {"time_step", p.run.time_step ? nlohmann::json(*p.run.time_step) : nullptr},
      {"stiff_elements",
       p.run.stiff_elements ? nlohmann::json(static_cast<int>(*p.run.stiff_elements)) : nullptr},
      {"receivers", p.run.receivers}};
  const std::string text = what.dump();
  std::uint64_t hash = fnv1a(text.data(), text.size(), 14695981039346656037ull);
  for (const Eigen::Vector3d& x : mesh.nodes) hash = fnv1a(x.data(), 3 * sizeof(double), hash);
  hash = fnv1a(mesh.element_nodes.data(), mesh.element_nodes.size() * sizeof(int), hash);
  return fmt::format("{:016x}", hash);
}

}  // namespace soil
