#include <catch2/catch.hpp>

#include <limits>

#include "haif/core/config.hpp"
#include "haif/core/error.hpp"

using haif::ConfigError;
using haif::ConfigReader;

namespace {

struct Sample {
  int count = 3;
  double rate = 0.5;
  std::string name = "default";
  bool flag = false;
};

Sample read_sample(const nlohmann::json& json) {
  Sample s;
  ConfigReader reader(json, "sample");
  reader.read("count", s.count);
  reader.read("rate", s.rate);
  reader.read("name", s.name);
  reader.read("flag", s.flag);
  reader.finish();
  return s;
}

std::string error_of(const nlohmann::json& json) {
  try {
    read_sample(json);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("config: absent keys keep their defaults, present keys override", "[core][config]") {
  const Sample s = read_sample({{"rate", 2}, {"name", "x"}});
  CHECK(s.count == 3);
  CHECK(s.rate == 2.0);
  CHECK(s.name == "x");
  CHECK_FALSE(s.flag);
}

TEST_CASE("config: an unknown key is an error that names it and suggests the close one", "[core][config]") {
  const std::string message = error_of({{"cuont", 4}});
  CHECK(message.find("sample.cuont") != std::string::npos);
  CHECK(message.find("did you mean 'count'") != std::string::npos);
}

TEST_CASE("config: a mistyped value is an error naming the key and the value", "[core][config]") {
  CHECK(error_of({{"count", "four"}}).find("sample.count: expected an integer") != std::string::npos);
  CHECK(error_of({{"count", 2.5}}).find("sample.count") != std::string::npos);
  CHECK(error_of({{"flag", 1}}).find("sample.flag: expected true or false") != std::string::npos);
  CHECK(error_of({{"rate", "fast"}}).find("sample.rate: expected a number") != std::string::npos);
  CHECK(error_of({{"count", 1e12}}).find("sample.count") != std::string::npos);
  CHECK(error_of(nlohmann::json::array()).find("expected a JSON object") != std::string::npos);
}

TEST_CASE("config: nested sections report their full path", "[core][config]") {
  const nlohmann::json json = {{"outer", {{"inner", 1}}}};
  ConfigReader top(json, "file.json");
  ConfigReader outer = top.child("outer");
  CHECK_THROWS_WITH(outer.finish(), Catch::Contains("file.json.outer.inner: unknown key"));
}

TEST_CASE("config: a file that is not JSON gives a one-line error with the file name", "[core][config]") {
  CHECK_THROWS_AS(haif::load_json_file("/nonexistent/config.json"), haif::FormatError);
  CHECK_THROWS_WITH(haif::load_json_file("/nonexistent/config.json"), Catch::Contains("/nonexistent/config.json"));
}

TEST_CASE("config: a number beyond a double is a FormatError, not a library exception", "[core][config]") {
  // Found by fuzzing: nlohmann reports it as out_of_range.406, which no reader caught.
  CHECK_THROWS_AS(haif::parse_json_text("{\"latent\": 3E7135}", "c.json"), haif::FormatError);
  CHECK_THROWS_WITH(haif::parse_json_text("{\"latent\": 3E7135}", "c.json"), Catch::StartsWith("c.json: invalid JSON: number overflow"));
  CHECK_THROWS_WITH(haif::parse_json_text("{\"a\": ", "c.json"), Catch::StartsWith("c.json: invalid JSON: "));
}

TEST_CASE("config: a file reader requires its keys and names the file and the path", "[core][config]") {
  const nlohmann::json doc = nlohmann::json::parse(R"({"n": 7, "x": 1.5, "ok": true, "name": "a", "list": [1, "two"], "none": null})");
  ConfigReader root = ConfigReader::for_file(doc, "m.json", "doc");
  CHECK(root.required("n").integer(0, 9) == 7);
  CHECK(root.required("x").number() == 1.5);
  CHECK(root.required("ok").boolean());
  CHECK(root.required("name").text() == "a");
  CHECK(root.required("none").is_null());
  const ConfigReader list = root.required("list");
  CHECK(list.size() == 2);
  CHECK(list.at(0).integer(0, 1) == 1);
  CHECK_THROWS_AS(root.required("gone"), haif::FormatError);
  CHECK_THROWS_WITH(root.required("gone"), "m.json: doc: missing key \"gone\"");
  CHECK_THROWS_WITH(root.required("n").integer(0, 5), "m.json: doc.n: must be in 0..5, got 7");
  CHECK_THROWS_WITH(list.at(1).integer(0, 5), "m.json: doc.list[1]: expected an integer");
  CHECK_THROWS_WITH(list.at(2), "m.json: doc.list: has no element 2");
  CHECK_THROWS_WITH(root.required("name").number(), "m.json: doc.name: expected a number");
  CHECK_THROWS_WITH(root.required("x").size(), "m.json: doc.x: expected an array");
  CHECK_THROWS_WITH(root.required("n").required("k"), "m.json: doc.n: expected an object");
  CHECK_THROWS_WITH(root.only_keys({"n", "x"}), "m.json: doc: unknown key \"list\"");
}

TEST_CASE("config: required reads on a config reader throw ConfigError", "[core][config]") {
  const nlohmann::json doc = {{"n", 1}};
  ConfigReader reader(doc, "cfg");
  CHECK_THROWS_AS(reader.required("m"), ConfigError);
  CHECK_THROWS_WITH(reader.required("n").boolean(), "cfg.n: expected true or false");
  CHECK_THROWS_WITH(reader.fail("broken"), "cfg: broken");
  // A file reader's optional reads keep their texts, with the file in front.
  ConfigReader file = ConfigReader::for_file(doc, "f.json", "cfg");
  bool flag = false;
  CHECK_THROWS_AS(file.read("n", flag), haif::FormatError);
  CHECK_THROWS_WITH(file.read("n", flag), "f.json: cfg.n: expected true or false, got 1");
}

TEST_CASE("config: a file reader refuses numbers that are not finite", "[core][config]") {
  // JSON text cannot spell them, but a document built in memory can hold them.
  const nlohmann::json doc = {{"v", std::numeric_limits<double>::infinity()}};
  ConfigReader root = ConfigReader::for_file(doc, "m.json", "doc");
  CHECK_THROWS_WITH(root.required("v").number(), "m.json: doc.v: not a finite number");
}
