#pragma once
// A file's FNV-1a 64-bit checksum, as hexadecimal: soilfe reports it for each load file it
// reads, and the prediction's report checks it against the load file it is given, so that
// soil results and loads of different runs are never reported together.
#include <cstdint>
#include <fstream>
#include <iterator>
#include <string>

namespace bumpwave {

inline std::string file_checksum(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::uint64_t hash = 14695981039346656037ull;
  for (std::istreambuf_iterator<char> it(in), end; it != end; ++it)
    hash = (hash ^ static_cast<unsigned char>(*it)) * 1099511628211ull;
  char text[17];
  for (int i = 15; i >= 0; --i, hash >>= 4) text[i] = "0123456789abcdef"[hash & 15];
  text[16] = '\0';
  return text;
}

}  // namespace bumpwave
