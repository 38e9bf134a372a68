#include "transfer/stored_transfer.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "mesh/nodal_mesh.h"
#include "transfer/road_strip.h"
#include "transfer/transfer_file.h"
#include "transfer/transfer_key.h"

namespace soil {

StoredTransfer stored_transfer(const PreparedRun& prepared, const std::string& path) {
  StoredTransfer s;
  const NodalMesh mesh = make_nodal_mesh(prepared.mesh, prepared.run.order);
  s.key = transfer_key(prepared, mesh);
  if (!std::filesystem::exists(path)) return s;
  const std::string stored_key = transfer_file_key(path);
  if (stored_key.empty())  // a load file given by mistake, say
    throw std::invalid_argument(fmt::format(
        "--transfer: {} exists and is not a transfer functions file (docs/transfer-format.md); "
        "not overwritten",
        path));
  if (stored_key != s.key) {
    s.why_not = fmt::format("of another site, mesh or receivers (key {})", stored_key);
    return s;
  }
  TransferFunctions stored = read_transfer_file(path);
  if (stored.duration < prepared.run.duration * (1 - 1e-12)) {
    s.why_not = fmt::format("of a shorter window ({:.3g} s)", stored.duration);
    return s;
  }
  std::vector<double> windows;
  for (std::size_t i = 0; i < prepared.loads.size(); ++i)
    windows.push_back(prepared.run.case_duration(i));
  const std::vector<int> needed = road_strip_nodes(mesh, prepared.loads, windows);
  if (!std::includes(stored.nodes.begin(), stored.nodes.end(), needed.begin(), needed.end())) {
    s.why_not = "of a road strip these loads leave";
    return s;
  }
  s.functions = std::move(stored);
  return s;
}

}  // namespace soil
