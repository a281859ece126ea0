#pragma once
// Strict JSON reading, for configs and for the documents a program saves. Defaults live in the
// config structs themselves (one place); a reader only overrides what the file names, and rejects
// any key it was not asked for, naming it. A saved file is read with required keys instead.
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace haif {

class ConfigReader {
 public:
  // `where` prefixes every error message, e.g. "maze" gives "maze.rooms_rows: ...". Errors are
  // ConfigError; `object` must be a JSON object.
  ConfigReader(const nlohmann::json& object, std::string where);
  // A reader of a saved document: `value` may be any JSON value, and every error is a
  // FormatError "<source>: <where>: <message>", e.g. "m.json: map.links[0].a: expected an integer".
  static ConfigReader for_file(const nlohmann::json& value, std::string source, std::string where);

  // Each read leaves `value` untouched when the key is absent, and throws (ConfigError, or
  // FormatError for a file) when the JSON type does not match.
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
  // A section of a file of sections: `out` = T::from_json(the section, its path) where the key is
  // present (T checks its own keys), untouched where it is not.
  template <class T>
  void section(const char* key, T& out) {
    if (has(key)) out = T::from_json(value_[key], path(key));
    child(key);
  }

  // Throws for the first key that no read(), child() or required() asked for, with a close match.
  void finish() const;

  const std::string& where() const { return where_; }
  std::string path(const char* key) const;

  // --- required reads, for saved documents (the errors use the type chosen at construction) ---
  // The value under `key`, of any type; "missing key" when absent.
  ConfigReader required(const char* key);
  // Throws "unknown key" for the first key not in `keys`, before anything is read.
  void only_keys(std::initializer_list<const char*> keys);
  // Element `index` of an array, named "<where>[<index>]".
  ConfigReader at(std::size_t index) const;
  std::size_t size() const;  // of an array
  bool is_null() const;
  double number() const;  // finite
  std::int64_t integer(std::int64_t lo, std::int64_t hi) const;
  bool boolean() const;
  std::string text() const;
  const nlohmann::json& value() const { return value_; }
  // Throws "<where>: <message>" as this reader's error type (with the source for files).
  [[noreturn]] void fail(const std::string& message) const;

 private:
  enum class Errors { kConfig, kFormat };
  ConfigReader(const nlohmann::json& value, std::string where, Errors errors, std::string source);

  [[noreturn]] void fail_at(const std::string& where, const std::string& message) const;
  const nlohmann::json* find(const char* key);

  const nlohmann::json& value_;
  std::string where_;
  Errors errors_ = Errors::kConfig;
  std::string source_;  // the file, for kFormat
  std::set<std::string> consumed_;
};

// Parses a JSON file; throws FormatError naming the file and the parse position.
nlohmann::json load_json_file(const std::string& path);
// The same for text read elsewhere; `source` names it in the error.
nlohmann::json parse_json_text(const std::string& text, const std::string& source);

// Throws ConfigError("<where>: <message>") unless `condition` holds.
void require_config(bool condition, const std::string& where, const std::string& message);

}  // namespace haif
