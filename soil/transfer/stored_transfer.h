#pragma once
// Whether the transfer functions in a file serve a run: of its site, mesh and receivers (the
// key), of a window at least as long, and recording a road strip that holds every node its
// loads reach (another draw of a population on the same mesh may leave it). When they do not,
// the run computes them anew and replaces the file.
#include <optional>
#include <string>

#include "setup/prepared_run.h"
#include "transfer/transfer_functions.h"

namespace soil {

struct StoredTransfer {
  std::string key;                             // the run's
  std::optional<TransferFunctions> functions;  // when the file's serve the run
  std::string why_not;                         // else, for a file that exists: what does not match
};

// Throws std::invalid_argument for another kind of file at `path` (never overwritten) and
// std::runtime_error for a damaged one.
StoredTransfer stored_transfer(const PreparedRun& prepared, const std::string& path);

}  // namespace soil
