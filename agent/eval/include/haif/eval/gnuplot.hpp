#pragma once
// Figures for the report are drawn by gnuplot (pngcairo terminal), run as a child process in a
// scratch folder; the PNG bytes come back for embedding.
#include <string>

namespace haif::eval {

// True when a `gnuplot` binary is on the PATH.
bool gnuplot_available();

class Gnuplot {
 public:
  // Creates a scratch folder; throws Error naming the fix when gnuplot is not installed.
  Gnuplot();
  ~Gnuplot();
  Gnuplot(const Gnuplot&) = delete;
  Gnuplot& operator=(const Gnuplot&) = delete;

  // Writes a data file into the scratch folder; returns its path, quoted for a gnuplot script.
  std::string data(const std::string& name, const std::string& content);
  // Runs `script` (which must not set terminal or output) and returns the PNG it drew.
  // Throws Error with gnuplot's first error line.
  std::string png(const std::string& script, int width, int height);
  // A path in the scratch folder, for other files the report makes (maze PNGs).
  std::string path(const std::string& name) const { return dir_ + "/" + name; }

 private:
  std::string dir_;
  int count_ = 0;
};

// `text` safe inside a single-quoted gnuplot string: quotes, backslashes and newlines become spaces.
std::string gnuplot_text(std::string text);

// Standard base64 (RFC 4648), for data: URIs.
std::string base64(const std::string& bytes);

}  // namespace haif::eval
