// libhaif_media.so: OpenCV's image codecs and video I/O behind media/backend.hpp.
#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <memory>

#include <opencv2/core/utils/logger.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "media/backend.hpp"

namespace {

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

bool encode_png(const std::uint8_t* rgb_pixels, int width, int height, std::vector<std::uint8_t>* png) {
  try {
    const cv::Mat rgb(height, width, CV_8UC3, const_cast<std::uint8_t*>(rgb_pixels));
    cv::Mat bgr;
    cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
    return cv::imencode(".png", bgr, *png);
  } catch (const cv::Exception&) {
    return false;
  }
}

bool decode_image(const std::uint8_t* bytes, std::size_t size, std::vector<std::uint8_t>* rgb_pixels, int* width, int* height) {
  try {
    const cv::Mat buffer(1, static_cast<int>(size), CV_8UC1, const_cast<std::uint8_t*>(bytes));
    const cv::Mat bgr = cv::imdecode(buffer, cv::IMREAD_COLOR);
    if (bgr.empty()) return false;
    cv::Mat rgb;
    cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
    *width = rgb.cols;
    *height = rgb.rows;
    const std::size_t row = static_cast<std::size_t>(rgb.cols) * 3;
    rgb_pixels->resize(row * static_cast<std::size_t>(rgb.rows));
    for (int y = 0; y < rgb.rows; ++y) std::memcpy(rgb_pixels->data() + row * static_cast<std::size_t>(y), rgb.ptr(y), row);
    return true;
  } catch (const cv::Exception&) {
    return false;
  }
}

void* open_video(const char* path, int fourcc, double fps, int width, int height) {
  auto writer = std::make_unique<cv::VideoWriter>();
  const QuietOpenCv quiet;
  if (!writer->open(path, cv::CAP_FFMPEG, fourcc, fps, cv::Size(width, height))) return nullptr;
  return writer.release();
}

void write_video_frame(void* video, const std::uint8_t* bgr, int width, int height) {
  const cv::Mat frame(height, width, CV_8UC3, const_cast<std::uint8_t*>(bgr));
  static_cast<cv::VideoWriter*>(video)->write(frame);
}

void close_video(void* video) {
  auto* writer = static_cast<cv::VideoWriter*>(video);
  writer->release();
  delete writer;
}

bool probe_video(const char* path, std::int64_t* frames, int* fourcc) {
  cv::VideoCapture capture;
  {
    const QuietOpenCv quiet;
    if (!capture.open(path, cv::CAP_FFMPEG)) return false;
  }
  *frames = static_cast<std::int64_t>(capture.get(cv::CAP_PROP_FRAME_COUNT));
  *fourcc = static_cast<int>(capture.get(cv::CAP_PROP_FOURCC));
  return true;
}

}  // namespace

extern "C" const haif::media::Backend* haif_media_backend() {
  static const haif::media::Backend backend{haif::media::kBackendVersion, encode_png, decode_image, open_video, write_video_frame, close_video,
                                            probe_video};
  return &backend;
}
