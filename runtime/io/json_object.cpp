#include "io/json_object.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace bumpwave {

using json = nlohmann::json;

JsonObject::JsonObject(const json& j, std::string path, const std::string& file,
                       std::set<std::string> allowed)
    : j_(j), path_(std::move(path)), file_(file) {
  if (!j.is_object()) fail("", "must be an object");
  for (const auto& [key, value] : j.items())
    if (!allowed.count(key)) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      fail(key, "unknown field (expected one of: " + list + ")");
    }
}

void JsonObject::fail(const std::string& key, const std::string& message) const {
  const std::string where = path_.empty() ? key : (key.empty() ? path_ : path_ + "." + key);
  throw std::invalid_argument(fmt::format("{}: {}: {}", file_, where, message));
}

const json& JsonObject::at(const std::string& key) const {
  if (!has(key)) fail(key, "missing");
  return j_.at(key);
}

double JsonObject::number(const std::string& key) const {
  const json& v = at(key);
  if (!v.is_number() || !std::isfinite(v.get<double>())) fail(key, "must be a finite number");
  return v.get<double>();
}

double JsonObject::positive(const std::string& key) const {
  const double v = number(key);
  if (!(v > 0)) fail(key, fmt::format("must be positive (got {})", v));
  return v;
}

double JsonObject::in_range(const std::string& key, double lo, double hi, const char* what) const {
  const double v = number(key);
  if (!(v >= lo && v < hi)) fail(key, fmt::format("{} (got {})", what, v));
  return v;
}

std::string JsonObject::text(const std::string& key) const {
  if (!at(key).is_string()) fail(key, "must be a string");
  return at(key).get<std::string>();
}

JsonObject JsonObject::object(const std::string& key, std::set<std::string> allowed) const {
  return JsonObject(at(key), path_.empty() ? key : path_ + "." + key, file_, std::move(allowed));
}

json parse_json_refusing_duplicates(const std::string& text, const std::string& file) {
  std::vector<std::set<std::string>> keys;  // of each object being read
  std::string duplicate;
  const json::parser_callback_t callback = [&](int, json::parse_event_t event, json& parsed) {
    if (event == json::parse_event_t::object_start) keys.emplace_back();
    if (event == json::parse_event_t::object_end && !keys.empty()) keys.pop_back();
    if (event == json::parse_event_t::key && !keys.empty() &&
        !keys.back().insert(parsed.get<std::string>()).second && duplicate.empty())
      duplicate = parsed.get<std::string>();
    return true;
  };
  json j;
  try {
    j = json::parse(text, callback);
  } catch (const json::parse_error& e) {
    throw std::invalid_argument(fmt::format("{}: not valid JSON: {}", file, e.what()));
  }
  if (!duplicate.empty())
    throw std::invalid_argument(
        fmt::format("{}: the key \"{}\" appears twice in one object", file, duplicate));
  return j;
}

}  // namespace bumpwave
