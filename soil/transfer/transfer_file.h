#pragma once
// The transfer functions' file (docs/transfer-format.md): a magic line, a JSON header, the
// strip's nodes, the statics and the spectra (float32), and an FNV-1a checksum of all before
// it. Written through a temporary and renamed; a file cut short, of another format or of
// another machine's byte order is refused with the reason.
#include <string>

#include "transfer/transfer_functions.h"

namespace soil {

void write_transfer_file(const TransferFunctions& t, const std::string& path);
// Throws std::runtime_error naming the file.
TransferFunctions read_transfer_file(const std::string& path);
// Only its key (the header), without reading the rest: "" when the file is not one.
std::string transfer_file_key(const std::string& path);

}  // namespace soil
