#pragma once
// Video files that browsers, notebooks and the HTML report play: H.264 in MP4 where OpenCV's
// FFmpeg has an H.264 encoder (Debian's has), else VP9 or VP8 in WebM, and only as a last
// resort MPEG-4 Part 2 (mp4v), which Chromium refuses, with a one-line warning. OpenCV stays out
// of this header.
#include <cstdint>
#include <memory>
#include <string>

namespace haif {

enum class VideoCodec { H264, VP9, VP8, Mpeg4Part2 };

// "h264", "vp9", "vp8", "mp4v".
const char* video_codec_name(VideoCodec codec);

// Writes frames of one size into a temporary file next to the video and moves it into place
// when finished, so that a failed run never leaves half a video behind.
class VideoWriter {
 public:
  // `path` ending in .webm asks for VP9, then VP8; any other path for H.264 in MP4. The file gets
  // the extension of the container written (.mp4, or .webm where there is no H.264 encoder), so
  // path() may differ from `path`. Throws Error when no codec can be opened.
  VideoWriter(const std::string& path, double fps, int width, int height);
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // One frame: width * height * 3 bytes, rows top to bottom, BGR (OpenCV's order).
  void write_bgr(const std::uint8_t* pixels);
  // Closes the video and renames it to path(); writing after this throws.
  void finish();

  // The file the video goes to (its extension may differ from the one asked for).
  const std::string& path() const;
  VideoCodec codec() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The codec of a video file read back from its container: "h264" (MP4 'avc1'), "vp9", "vp8",
// "mp4v", another FourCC in lower case, or "" when the file cannot be read as a video.
std::string video_codec_of_file(const std::string& path);

// The frames a video file's container says it holds; -1 when it cannot be read as a video (a
// file cut short by a full disk has no index).
std::int64_t video_frames_of_file(const std::string& path);

}  // namespace haif
