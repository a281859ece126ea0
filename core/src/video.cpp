#include "haif/core/video.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <vector>

#include "haif/core/error.hpp"
#include "media/module.hpp"

namespace haif {
namespace {

struct Candidate {
  VideoCodec codec;
  int fourcc;
  const char* extension;
};

// OpenCV's VideoWriter::fourcc, without OpenCV in this file.
constexpr int fourcc(char a, char b, char c, char d) {
  return (a & 255) + ((b & 255) << 8) + ((c & 255) << 16) + ((d & 255) << 24);
}

bool ends_with(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() && text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string with_extension(const std::string& path, const char* extension) {
  return std::filesystem::path(path).replace_extension(extension).string();
}

std::vector<Candidate> candidates_for(const std::string& path) {
  const Candidate h264{VideoCodec::H264, fourcc('a', 'v', 'c', '1'), ".mp4"};
  const Candidate vp9{VideoCodec::VP9, fourcc('V', 'P', '9', '0'), ".webm"};
  const Candidate vp8{VideoCodec::VP8, fourcc('V', 'P', '8', '0'), ".webm"};
  const Candidate mp4v{VideoCodec::Mpeg4Part2, fourcc('m', 'p', '4', 'v'), ".mp4"};
  if (ends_with(path, ".webm")) return {vp9, vp8, h264, mp4v};
  return {h264, vp9, vp8, mp4v};
}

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
  void* writer = nullptr;  // the media module's handle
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
  const media::Backend& media = media::backend();
  for (const Candidate& c : candidates_for(path)) {
    const std::string target = ends_with(path, c.extension) ? path : with_extension(path, c.extension);
    // The partial file keeps the extension: OpenCV picks the container by it.
    const std::string partial = with_extension(target, (std::string(".partial") + c.extension).c_str());
    impl_->writer = media.open_video(partial.c_str(), c.fourcc, fps, width, height);
    if (impl_->writer != nullptr) {
      impl_->path = target;
      impl_->partial = partial;
      impl_->codec = c.codec;
      break;
    }
    std::error_code ignored;
    std::filesystem::remove(partial, ignored);
  }
  if (impl_->path.empty()) throw Error("video: OpenCV cannot write " + path + " (no H.264, VP9, VP8 or MPEG-4 encoder in its FFmpeg)");
  if (impl_->codec == VideoCodec::Mpeg4Part2) {
    std::fprintf(stderr, "haif: warning: %s is MPEG-4 Part 2 (mp4v), which browsers do not play: this OpenCV has no H.264, VP9 or VP8 encoder\n",
                 impl_->path.c_str());
  }
}

VideoWriter::~VideoWriter() {
  if (impl_->finished || impl_->writer == nullptr) return;
  media::backend().close_video(impl_->writer);
  std::error_code ignored;
  std::filesystem::remove(impl_->partial, ignored);
}

void VideoWriter::write_bgr(const std::uint8_t* pixels) {
  if (impl_->finished) throw Error("video: " + impl_->path + " is already finished");
  media::backend().write_video_frame(impl_->writer, pixels, impl_->width, impl_->height);
}

void VideoWriter::finish() {
  if (impl_->finished) return;
  media::backend().close_video(impl_->writer);
  impl_->writer = nullptr;
  std::filesystem::rename(impl_->partial, impl_->path);
  impl_->finished = true;
}

const std::string& VideoWriter::path() const { return impl_->path; }
VideoCodec VideoWriter::codec() const { return impl_->codec; }

std::int64_t video_frames_of_file(const std::string& path) {
  std::int64_t frames = -1;
  int tag = 0;
  if (!media::backend().probe_video(path.c_str(), &frames, &tag)) return -1;
  return frames;
}

std::string video_codec_of_file(const std::string& path) {
  std::int64_t frames = 0;
  int fourcc = 0;
  if (!media::backend().probe_video(path.c_str(), &frames, &fourcc)) return "";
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
