#pragma once
// The HTML pieces shared by the report's pages: `haif report` and a sweep's section of it.
#include <string>

namespace haif::eval {

// `text` with <, >, & and " escaped, safe as element content and inside a quoted attribute.
std::string html_escape(const std::string& text);
// An <img> showing `png` (PNG bytes) from a data: URI, so that the page stands alone.
std::string html_png(const std::string& png, const std::string& alt);
// A <video> playing the file at `path` from a data: URI (MP4 or WebM, by the codec read back
// from the file). Throws FormatError when the file is not a video.
std::string html_video(const std::string& path);

}  // namespace haif::eval
