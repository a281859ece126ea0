#include "haif/core/video.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <vector>

#include <fcntl.h>
#include <unistd.h>

#include <opencv2/core/utils/logger.hpp>
#include <opencv2/videoio.hpp>

#include "haif/core/error.hpp"

namespace haif {
namespace {

struct Candidate {
  VideoCodec codec;
  int fourcc;
  const char* extension;
};

bool ends_with(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() && text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string with_extension(const std::string& path, const char* extension) {
  return std::filesystem::path(path).replace_extension(extension).string();
}

std::vector<Candidate> candidates_for(const std::string& path) {
  const Candidate h264{VideoCodec::H264, cv::VideoWriter::fourcc('a', 'v', 'c', '1'), ".mp4"};
  const Candidate vp9{VideoCodec::VP9, cv::VideoWriter::fourcc('V', 'P', '9', '0'), ".webm"};
  const Candidate vp8{VideoCodec::VP8, cv::VideoWriter::fourcc('V', 'P', '8', '0'), ".webm"};
  const Candidate mp4v{VideoCodec::Mpeg4Part2, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), ".mp4"};
  if (ends_with(path, ".webm")) return {vp9, vp8, h264, mp4v};
  return {h264, vp9, vp8, mp4v};
}

// OpenCV and FFmpeg explain each refused codec or container tag on stderr, partly through
// OpenCV's logger and partly with fprintf ("tag 'VP90' is not supported with ... 'webm'", printed
// for every WebM although the file is fine): only the outcome matters here, so both are silenced
// while a file is opened (nothing else of haif's writes to stderr at that moment).
class QuietOpenCv {
 public:
  QuietOpenCv() : previous_(cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT)) {
    std::fflush(stderr);
    saved_stderr_ = ::dup(STDERR_FILENO);
    const int null = ::open("/dev/null", O_WRONLY);
    if (saved_stderr_ >= 0 && null >= 0) ::dup2(null, STDERR_FILENO);
    if (null >= 0) ::close(null);
  }
  ~QuietOpenCv() {
    std::fflush(stderr);
    if (saved_stderr_ >= 0) {
      ::dup2(saved_stderr_, STDERR_FILENO);
      ::close(saved_stderr_);
    }
    cv::utils::logging::setLogLevel(previous_);
  }
  QuietOpenCv(const QuietOpenCv&) = delete;
  QuietOpenCv& operator=(const QuietOpenCv&) = delete;

 private:
  cv::utils::logging::LogLevel previous_;
  int saved_stderr_ = -1;
};

}  // namespace

const char* video_codec_name(VideoCodec codec) {
  switch (codec) {
    case VideoCodec::H264: return "h264";
    case VideoCodec::VP9: return "vp9";
    case VideoCodec::VP8: return "vp8";
    case VideoCodec::Mpeg4Part2: return "mp4v";
  }
  return "?";
}

struct VideoWriter::Impl {
  cv::VideoWriter writer;
  std::string path, partial;
  VideoCodec codec = VideoCodec::H264;
  int width = 0, height = 0;
  bool finished = false;
};

VideoWriter::VideoWriter(const std::string& path, double fps, int width, int height) : impl_(std::make_unique<Impl>()) {
  impl_->width = width;
  impl_->height = height;
  // OpenCV only says that no codec opened; a missing folder is the likelier cause.
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  if (!folder.empty() && !std::filesystem::is_directory(folder)) throw Error("video: cannot write " + path + ": no such folder " + folder.string());
  {
    const QuietOpenCv quiet;
    for (const Candidate& c : candidates_for(path)) {
      const std::string target = ends_with(path, c.extension) ? path : with_extension(path, c.extension);
      // The partial file keeps the extension: OpenCV picks the container by it.
      const std::string partial = with_extension(target, (std::string(".partial") + c.extension).c_str());
      if (impl_->writer.open(partial, cv::CAP_FFMPEG, c.fourcc, fps, cv::Size(width, height))) {
        impl_->path = target;
        impl_->partial = partial;
        impl_->codec = c.codec;
        break;
      }
      std::error_code ignored;
      std::filesystem::remove(partial, ignored);
    }
  }
  if (impl_->path.empty()) throw Error("video: OpenCV cannot write " + path + " (no H.264, VP9, VP8 or MPEG-4 encoder in its FFmpeg)");
  if (impl_->codec == VideoCodec::Mpeg4Part2) {
    std::fprintf(stderr, "haif: warning: %s is MPEG-4 Part 2 (mp4v), which browsers do not play: this OpenCV has no H.264, VP9 or VP8 encoder\n",
                 impl_->path.c_str());
  }
}

VideoWriter::~VideoWriter() {
  if (impl_->finished) return;
  impl_->writer.release();
  std::error_code ignored;
  std::filesystem::remove(impl_->partial, ignored);
}

void VideoWriter::write_bgr(const std::uint8_t* pixels) {
  if (impl_->finished) throw Error("video: " + impl_->path + " is already finished");
  const cv::Mat frame(impl_->height, impl_->width, CV_8UC3, const_cast<std::uint8_t*>(pixels));
  impl_->writer.write(frame);
}

void VideoWriter::finish() {
  if (impl_->finished) return;
  impl_->writer.release();
  std::filesystem::rename(impl_->partial, impl_->path);
  impl_->finished = true;
}

const std::string& VideoWriter::path() const { return impl_->path; }
VideoCodec VideoWriter::codec() const { return impl_->codec; }

std::int64_t video_frames_of_file(const std::string& path) {
  cv::VideoCapture capture;
  {
    const QuietOpenCv quiet;
    if (!capture.open(path, cv::CAP_FFMPEG)) return -1;
  }
  return static_cast<std::int64_t>(capture.get(cv::CAP_PROP_FRAME_COUNT));
}

std::string video_codec_of_file(const std::string& path) {
  cv::VideoCapture capture;
  {
    const QuietOpenCv quiet;
    if (!capture.open(path, cv::CAP_FFMPEG)) return "";
  }
  const int fourcc = static_cast<int>(capture.get(cv::CAP_PROP_FOURCC));
  std::string tag;
  for (int shift = 0; shift < 32 && fourcc != 0; shift += 8) tag += static_cast<char>(std::tolower((fourcc >> shift) & 0xff));
  if (tag == "avc1" || tag == "h264") return "h264";
  if (!tag.empty()) return tag;
  // WebM (Matroska) stores no FourCC but the codec's name, in its track header.
  std::ifstream file(path, std::ios::binary);
  std::string head(8192, '\0');
  file.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(file.gcount()));
  if (head.find("V_VP9") != std::string::npos) return "vp9";
  if (head.find("V_VP8") != std::string::npos) return "vp8";
  return "";
}

}  // namespace haif
