// `haif report` builds a self-contained page from a small results folder, including the haif
// per-episode plots when a steps file carries its diagnostics, and fails with one clear line
// when gnuplot is missing or the folder is not a results folder.
#include <catch2/catch.hpp>

#include <filesystem>

#include <nlohmann/json.hpp>

#include "haif/core/files.hpp"
#include "haif/core/video.hpp"
#include "haif/eval/gnuplot.hpp"
#include "haif/eval/html.hpp"
#include "test_support.hpp"

using namespace haif;
namespace fs = std::filesystem;

namespace {

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

}  // namespace

TEST_CASE("base64 follows RFC 4648", "[report]") {
  CHECK(eval::base64("") == "");
  CHECK(eval::base64("f") == "Zg==");
  CHECK(eval::base64("fo") == "Zm8=");
  CHECK(eval::base64("foo") == "Zm9v");
  CHECK(eval::base64("foobar") == "Zm9vYmFy");
  CHECK(eval::base64(std::string("\x00\xff\xfe", 3)) == "AP/+");  // binary bytes, as in a PNG
}

TEST_CASE("the report builds from a small results folder", "[report]") {
  const std::string root = haif::test::scratch_path("report");
  const std::string bin = haif::test::haif_binary();
  for (const char* suite : {"exploration", "goal"}) {
    const auto r = haif::test::run_command(bin + " eval -q --suite " + suite + " --agents oracle,frontier,bounce --rooms 2x2,2x3 --seeds 1:4 --steps 1 --out " +
                                           root + "/" + suite);
    REQUIRE(r.exit_code == 0);
  }
  // A haif-like episode: the frontier's steps file with the diagnostics the haif agent will write.
  const std::string steps_path = root + "/goal/steps/frontier/goal/2x2/1.jsonl";
  int step = 0;
  std::string source = read_file(steps_path), patched;
  std::size_t begin = 0;
  while (begin < source.size()) {
    const auto end = source.find('\n', begin);
    auto s = nlohmann::json::parse(source.substr(begin, end - begin));
    s["diagnostics"] = {{"info_gain", 0.1 * (step % 7)}, {"place", step < 10 ? 0 : 1},
                        {"place_probabilities", {{"0", step < 10 ? 0.9 : 0.2}, {"1", step < 10 ? 0.1 : 0.8}}}};
    patched += s.dump() + "\n";
    ++step;
    begin = end + 1;
  }
  write_file_atomic(steps_path, patched);

  const std::string out = root + "/report.html";
  if (!eval::gnuplot_available()) {
    const auto r = haif::test::run_command(bin + " report " + root + "/exploration --out " + out);
    CHECK(r.exit_code == 1);
    CHECK(r.output.find("gnuplot is not installed") != std::string::npos);
    HAIF_SKIP_OR_FAIL("gnuplot is missing: only the error path was tested (tools/setup.sh installs it)");
    return;
  }
  const auto r = haif::test::run_command(bin + " report " + root + "/exploration " + root + "/goal --out " + out);
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  const std::string html = read_file(out);
  CHECK(html.find("<!DOCTYPE html>") == 0);
  CHECK(html.find("Suite: exploration") != std::string::npos);
  CHECK(html.find("Suite: goal") != std::string::npos);
  CHECK(html.find("as reported") != std::string::npos);
  CHECK(html.find("C-BET") != std::string::npos);
  CHECK(html.find("DreamerV3") != std::string::npos);
  CHECK(html.find("information gain") != std::string::npos);
  // Coverage figures (2 configurations), ratio boxes (3 + 3 with "all"), trajectories (8 of 12), haif plots (2).
  CHECK(count(html, "src=\"data:image/png;base64,iVBORw0KGgo") == 2 + 6 + 8 + 2);
  CHECK(html.find("src=\"http") == std::string::npos);  // self-contained
}

// Folders run at several perturbation levels give a robustness table per layout (an agent's
// success and steps over the oracle at each level, clean first, mildest to worst) and its figures;
// clean folders alone give none.
TEST_CASE("the report draws each agent against the perturbation level", "[report][perturb]") {
  if (!eval::gnuplot_available()) HAIF_SKIP_OR_FAIL("gnuplot is missing: the robustness figures are not tested (tools/setup.sh installs it)");
  const std::string root = haif::test::scratch_path("report_robustness");
  const std::string bin = haif::test::haif_binary();
  for (const std::string level : {"none", "severe", "mild"}) {
    const std::string perturb = level == "none" ? "" : " --perturb " + level;
    const auto r = haif::test::run_command(bin + " eval -q --agents frontier,bounce --rooms 2x2 --seeds 1:3" + perturb + " --out " + root + "/" + level);
    REQUIRE(r.exit_code == 0);
  }
  const std::string out = root + "/report.html";
  const auto clean = haif::test::run_command(bin + " report " + root + "/none --out " + out);
  REQUIRE(clean.exit_code == 0);
  CHECK(read_file(out).find("Robustness") == std::string::npos);

  const auto r = haif::test::run_command(bin + " report " + root + "/severe " + root + "/none " + root + "/mild --out " + out);
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  const std::string html = read_file(out);
  const auto section = html.find("Robustness: against the perturbation level");
  REQUIRE(section != std::string::npos);
  CHECK(html.find("<table><tr><th>2x2</th><th>none</th><th>mild</th><th>severe</th></tr>", section) != std::string::npos);
  CHECK(html.find("<tr><td>frontier</td><td>100 % <small>(2)</small>", section) != std::string::npos);
  CHECK(html.find("alt=\"success rate against perturbation, 2x2\"", section) != std::string::npos);
  CHECK(html.find("alt=\"steps over the oracle (median) against perturbation, 2x2\"", section) != std::string::npos);
}

TEST_CASE("haif report fails with one line for a missing gnuplot or a bad folder", "[report]") {
  const std::string bin = haif::test::haif_binary();
  const std::string dir = haif::test::scratch_dir("report_bad");
  auto r = haif::test::run_command(bin + " report " + dir + " --out " + dir + "/r.html");
  CHECK(r.exit_code == 1);
  CHECK(r.output.find("no such results file") != std::string::npos);
  r = haif::test::run_command("env PATH=/nonexistent " + bin + " report " + dir + " --out " + dir + "/r.html");
  CHECK(r.exit_code == 1);
  CHECK(r.output.find("haif: error: gnuplot is not installed") == 0);
  CHECK_FALSE(fs::exists(dir + "/r.html"));
}

TEST_CASE("haif report --video embeds a playable video, and refuses a file that is none", "[report]") {
  if (!eval::gnuplot_available()) {
    HAIF_SKIP_OR_FAIL("gnuplot is missing: the report is not tested (tools/setup.sh installs it)");
    return;
  }
  const std::string root = haif::test::scratch_path("report_video");
  const std::string bin = haif::test::haif_binary();
  REQUIRE(haif::test::run_command(bin + " eval -q --suite exploration --agents oracle --rooms 2x2 --seeds 1:2 --out " + root).exit_code == 0);
  {
    VideoWriter video(root + "/episode.mp4", 10.0, 64, 48);
    const std::vector<std::uint8_t> frame(64 * 48 * 3, 90);
    for (int t = 0; t < 5; ++t) video.write_bgr(frame.data());
    video.finish();
  }
  auto r = haif::test::run_command(bin + " report " + root + " --video " + root + "/episode.mp4 --out " + root + "/r.html");
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  const std::string html = read_file(root + "/r.html");
  CHECK(count(html, "<video controls") == 1);
  CHECK(html.find("src=\"data:video/mp4;base64,") != std::string::npos);
  write_file_atomic(root + "/notes.txt", "not a video");
  r = haif::test::run_command(bin + " report " + root + " --video " + root + "/notes.txt --out " + root + "/r2.html");
  CHECK(r.exit_code == 1);
  CHECK(r.output.find("haif: error: ") == 0);
  CHECK(r.output.find("not a video file") != std::string::npos);
  CHECK_FALSE(fs::exists(root + "/r2.html"));
}

TEST_CASE("report HTML escapes text and embeds PNGs as data URIs", "[report]") {
  CHECK(eval::html_escape("a<b>&\"c\"") == "a&lt;b&gt;&amp;&quot;c&quot;");
  CHECK(eval::html_png("foo", "x\"y") == "<img alt=\"x&quot;y\" src=\"data:image/png;base64,Zm9v\">");
  CHECK(eval::gnuplot_text("it's a\\b\nc") == "it s a b c");
}
