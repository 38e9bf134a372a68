#pragma once
// JSON input files checked field by field: every problem names the file and the offending
// field ("run.json: site.layers[1].thickness: must be positive"). soilfe's run files and the
// driver's scenario files are read with these.
#include <nlohmann/json.hpp>
#include <set>
#include <string>

namespace bumpwave {

// A JSON object with its path, for messages; every key it has must be one it knows.
class JsonObject {
 public:
  using json = nlohmann::json;
  // Throws std::invalid_argument if j is not an object or has a key not in `allowed`.
  JsonObject(const json& j, std::string path, const std::string& file,
             std::set<std::string> allowed);

  [[noreturn]] void fail(const std::string& key, const std::string& message) const;
  bool has(const std::string& key) const { return j_.contains(key) && !j_.at(key).is_null(); }
  const json& at(const std::string& key) const;
  double number(const std::string& key) const;  // finite
  double positive(const std::string& key) const;
  // lo <= value < hi, else `what` (e.g. "must be in [0, 0.5)") and the value.
  double in_range(const std::string& key, double lo, double hi, const char* what) const;
  std::string text(const std::string& key) const;
  JsonObject object(const std::string& key, std::set<std::string> allowed) const;
  const std::string& path() const { return path_; }
  const json& value() const { return j_; }

 private:
  const json& j_;
  std::string path_;
  const std::string& file_;
};

// JSON allows a key twice in one object and keeps the last: a file that sets a field twice is
// refused instead, naming the key. Throws std::invalid_argument naming `file`.
nlohmann::json parse_json_refusing_duplicates(const std::string& text, const std::string& file);

}  // namespace bumpwave
