#pragma once
// Strict JSON configuration reading. Defaults live in the config structs themselves (one place);
// a reader only overrides what the file names, and rejects any key it was not asked for, naming it.
#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace haif {

class ConfigReader {
 public:
  // `where` prefixes every error message, e.g. "maze" gives "maze.rooms_rows: ...".
  ConfigReader(const nlohmann::json& object, std::string where);

  // Each read leaves `value` untouched when the key is absent, and throws ConfigError when the
  // JSON type does not match.
  void read(const char* key, bool& value);
  void read(const char* key, int& value);
  void read(const char* key, std::int64_t& value);
  void read(const char* key, std::uint64_t& value);
  void read(const char* key, double& value);
  void read(const char* key, std::string& value);
  void read(const char* key, std::vector<std::string>& value);
  void read(const char* key, std::vector<int>& value);

  bool has(const char* key) const;
  // A nested object; its keys are checked by the child's own finish().
  ConfigReader child(const char* key);

  // Throws ConfigError for the first key that no read() asked for, with a close match if any.
  void finish() const;

  const std::string& where() const { return where_; }
  std::string path(const char* key) const;

 private:
  const nlohmann::json* find(const char* key);

  const nlohmann::json& object_;
  std::string where_;
  std::set<std::string> consumed_;
};

// Parses a JSON file; throws FormatError naming the file and the parse position.
nlohmann::json load_json_file(const std::string& path);
// The same for text read elsewhere; `source` names it in the error.
nlohmann::json parse_json_text(const std::string& text, const std::string& source);

// Throws ConfigError("<where>: <message>") unless `condition` holds.
void require_config(bool condition, const std::string& where, const std::string& message);

}  // namespace haif
