#include "transfer/transfer_file.h"

#include <fmt/format.h>

#include <bit>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "io/atomic_write.h"

namespace soil {
namespace {

using nlohmann::json;

const std::string magic = "bumpwave transfer functions 1\n";

std::uint64_t fnv1a(const char* data, std::size_t size) {
  std::uint64_t hash = 14695981039346656037ull;
  for (std::size_t i = 0; i < size; ++i)
    hash = (hash ^ static_cast<unsigned char>(data[i])) * 1099511628211ull;
  return hash;
}

template <class T>
void append(std::string& out, const T* values, std::size_t count) {
  out.append(reinterpret_cast<const char*>(values), count * sizeof(T));
}

json header(const TransferFunctions& t) {
  json receivers = json::array();
  for (const auto& r : t.receivers) receivers.push_back({r[0], r[1]});
  return {{"key", t.key},
          {"byte_order", "little"},
          {"receivers", receivers},
          {"time_step_s", t.time_step},
          {"stride", t.stride},
          {"output_stride", t.output_stride},
          {"duration_s", t.duration},
          {"recorded_s", t.recorded},
          {"transform_length", t.transform_length},
          {"bins", t.bins},
          {"max_frequency_hz", t.max_frequency},
          {"nodes", t.nodes.size()}};
}

// Reads what the header says, naming the file and the field.
void read_header(const json& h, TransferFunctions& t, const std::string& path) {
  try {
    t.key = h.at("key").get<std::string>();
    if (h.at("byte_order").get<std::string>() != "little")
      throw std::runtime_error("byte_order: not little-endian");
    for (const auto& r : h.at("receivers")) t.receivers.push_back({r.at(0), r.at(1)});
    t.time_step = h.at("time_step_s");
    t.stride = h.at("stride");
    t.output_stride = h.at("output_stride");
    t.duration = h.at("duration_s");
    t.recorded = h.at("recorded_s");
    t.transform_length = h.at("transform_length");
    t.bins = h.at("bins");
    t.max_frequency = h.at("max_frequency_hz");
    t.nodes.resize(h.at("nodes").get<std::size_t>());
  } catch (const json::exception& e) {
    throw std::runtime_error(fmt::format("{}: header: {}", path, e.what()));
  }
  if (t.stride < 1 || t.output_stride % t.stride != 0 || !(t.time_step > 0) || t.bins < 1 ||
      t.bins > t.transform_length / 2 + 1 || t.receivers.empty())
    throw std::runtime_error(fmt::format("{}: header: inconsistent sizes", path));
}

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot open: {}", path, std::strerror(errno)));
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The header's JSON and where the arrays start; throws unless the file begins as one.
json parse_start(const std::string& bytes, const std::string& path, std::size_t& offset) {
  if (bytes.compare(0, magic.size(), magic) != 0)
    throw std::runtime_error(fmt::format("{}: not a transfer functions file (format 1)", path));
  std::uint64_t length = 0;
  if (bytes.size() < magic.size() + 8)
    throw std::runtime_error(fmt::format("{}: cut short in its header", path));
  std::memcpy(&length, bytes.data() + magic.size(), 8);
  offset = magic.size() + 8 + length;
  if (bytes.size() < offset)
    throw std::runtime_error(fmt::format("{}: cut short in its header", path));
  try {
    return json::parse(bytes.substr(magic.size() + 8, length));
  } catch (const json::exception& e) {
    throw std::runtime_error(fmt::format("{}: header: {}", path, e.what()));
  }
}

}  // namespace

void write_transfer_file(const TransferFunctions& t, const std::string& path) {
  static_assert(std::endian::native == std::endian::little, "the format is little-endian");
  const std::string head = header(t).dump();
  std::string out = magic;
  const std::uint64_t length = head.size();
  append(out, &length, 1);
  out += head;
  std::vector<std::int32_t> nodes(t.nodes.begin(), t.nodes.end());
  append(out, nodes.data(), nodes.size());
  append(out, t.statics.data(), static_cast<std::size_t>(t.statics.size()));
  append(out, t.spectra.data(), t.spectra.size());
  const std::uint64_t checksum = fnv1a(out.data(), out.size());
  append(out, &checksum, 1);
  bumpwave::write_atomically(path, out);
}

TransferFunctions read_transfer_file(const std::string& path) {
  const std::string bytes = read_all(path);
  std::size_t offset = 0;
  TransferFunctions t;
  read_header(parse_start(bytes, path, offset), t, path);
  const std::size_t dofs = 3 * t.nodes.size(), cases = static_cast<std::size_t>(t.cases());
  const std::size_t expected = offset + 4 * t.nodes.size() + 8 * dofs * cases +
                               8 * dofs * cases * static_cast<std::size_t>(t.bins) + 8;
  if (bytes.size() != expected)
    throw std::runtime_error(fmt::format("{}: {} bytes where its header asks for {} (cut short?)",
                                         path, bytes.size(), expected));
  std::uint64_t checksum = 0;
  std::memcpy(&checksum, bytes.data() + expected - 8, 8);
  if (checksum != fnv1a(bytes.data(), expected - 8))
    throw std::runtime_error(fmt::format("{}: checksum does not match (a damaged file)", path));
  const char* p = bytes.data() + offset;
  std::vector<std::int32_t> nodes(t.nodes.size());
  std::memcpy(nodes.data(), p, 4 * nodes.size());
  p += 4 * nodes.size();
  t.nodes.assign(nodes.begin(), nodes.end());
  t.statics.resize(static_cast<Eigen::Index>(dofs), static_cast<Eigen::Index>(cases));
  std::memcpy(t.statics.data(), p, 8 * dofs * cases);
  p += 8 * dofs * cases;
  t.spectra.resize(dofs * cases * static_cast<std::size_t>(t.bins));
  std::memcpy(t.spectra.data(), p, 8 * t.spectra.size());
  return t;
}

std::string transfer_file_key(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "";
  std::string start(magic.size() + 8, '\0');
  if (!in.read(start.data(), static_cast<std::streamsize>(start.size())) ||
      start.compare(0, magic.size(), magic) != 0)
    return "";
  std::uint64_t length = 0;
  std::memcpy(&length, start.data() + magic.size(), 8);
  if (length > (1u << 24)) return "";
  std::string head(length, '\0');
  if (!in.read(head.data(), static_cast<std::streamsize>(length))) return "";
  const json h = json::parse(head, nullptr, false);
  return h.is_object() && h.contains("key") && h["key"].is_string() ? h["key"].get<std::string>()
                                                                    : "";
}

}  // namespace soil
