#include "haif/eval/html.hpp"

#include "haif/core/error.hpp"
#include "haif/core/files.hpp"
#include "haif/core/video.hpp"
#include "haif/eval/gnuplot.hpp"

namespace haif::eval {

std::string html_escape(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string html_png(const std::string& png, const std::string& alt) {
  return "<img alt=\"" + html_escape(alt) + "\" src=\"data:image/png;base64," + base64(png) + "\">";
}

std::string html_video(const std::string& path) {
  const std::string codec = video_codec_of_file(path);
  if (codec.empty()) throw FormatError(path + ": not a video file OpenCV can read");
  const std::string type = codec == "vp9" || codec == "vp8" ? "video/webm" : "video/mp4";
  std::string html = "<video controls muted preload=\"auto\" src=\"data:" + type + ";base64," + base64(read_file(path)) + "\"></video>";
  if (codec != "h264" && codec != "vp9" && codec != "vp8") {
    html += "<p class=\"note\">This video is " + html_escape(codec) + ", which browsers do not play; re-record it with <code>haif run</code>.</p>";
  }
  return html;
}

}  // namespace haif::eval
