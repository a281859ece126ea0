#include "haif/eval/gnuplot.hpp"

#include <openssl/evp.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "haif/core/error.hpp"
#include "haif/core/files.hpp"
#include "haif/core/process.hpp"

namespace haif::eval {
namespace {

std::string first_error_line(const std::string& text) {
  std::size_t begin = 0;
  std::string last;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(begin, end - begin);
    if (line.find_first_not_of(" ^") != std::string::npos) last = line;
    if (line.find("error") != std::string::npos || line.find("rror") != std::string::npos) return line;
    begin = end + 1;
  }
  return last;
}

}  // namespace

bool gnuplot_available() { return run_shell("command -v gnuplot").exit_code == 0; }

Gnuplot::Gnuplot() {
  if (!gnuplot_available()) {
    throw Error("gnuplot is not installed: haif report draws its figures with it (apt-get install gnuplot-nox)");
  }
  std::string pattern = (std::filesystem::temp_directory_path() / "haif-report-XXXXXX").string();
  if (mkdtemp(pattern.data()) == nullptr) throw Error("cannot create a scratch folder for the report figures in " + pattern);
  dir_ = pattern;
}

Gnuplot::~Gnuplot() {
  std::error_code ignored;
  std::filesystem::remove_all(dir_, ignored);
}

std::string Gnuplot::data(const std::string& name, const std::string& content) {
  const std::string path = dir_ + "/" + name;
  write_file_atomic(path, content);
  return "'" + path + "'";
}

std::string Gnuplot::png(const std::string& script, int width, int height) {
  const std::string base = dir_ + "/figure" + std::to_string(count_++);
  const std::string full = "set terminal pngcairo size " + std::to_string(width) + "," + std::to_string(height) +
                           " font 'sans,10' noenhanced\nset output '" + base + ".png'\n" + script + "\nunset output\n";
  write_file_atomic(base + ".gp", full);
  const CommandOutput out = run_shell("gnuplot '" + base + ".gp'");
  if (out.exit_code != 0 || !std::filesystem::exists(base + ".png")) {
    throw Error("gnuplot failed on " + base + ".gp: " + first_error_line(out.output));
  }
  return read_file(base + ".png");
}

std::string gnuplot_text(std::string text) {
  for (char& c : text) {
    if (c == '\'' || c == '\\' || c == '\n') c = ' ';
  }
  return text;
}

std::string base64(const std::string& bytes) {
  std::string out(4 * ((bytes.size() + 2) / 3) + 1, '\0');  // EVP_EncodeBlock writes a final NUL
  const int written = EVP_EncodeBlock(reinterpret_cast<unsigned char*>(out.data()), reinterpret_cast<const unsigned char*>(bytes.data()),
                                      static_cast<int>(bytes.size()));
  out.resize(static_cast<std::size_t>(written));
  return out;
}

}  // namespace haif::eval
