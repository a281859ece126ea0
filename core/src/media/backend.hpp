#pragma once
// What haif_core asks of libhaif_media.so, the module that holds OpenCV's image codecs and video
// I/O. Those two OpenCV libraries bring ~230 shared libraries (FFmpeg, GDAL, GStreamer, ...) whose
// loading cost every process ~0.17 s; as a module they are loaded by the processes that write or
// read a PNG or a video, and no other. Plain C-compatible signatures: nothing but bytes and
// status codes cross the boundary, so no exception has to.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace haif::media {

// Raised whenever a signature below changes; the loader refuses a module of another version.
constexpr int kBackendVersion = 1;

struct Backend {
  int version;
  // RGB pixels, rows top to bottom, to PNG bytes; false when OpenCV cannot encode them.
  bool (*encode_png)(const std::uint8_t* rgb, int width, int height, std::vector<std::uint8_t>* png);
  // Any image OpenCV reads to RGB pixels; false when the bytes are not an image.
  bool (*decode_image)(const std::uint8_t* bytes, std::size_t size, std::vector<std::uint8_t>* rgb, int* width, int* height);
  // A video writer on `path` (OpenCV picks the container by its extension) with FFmpeg's encoder
  // for `fourcc`; nullptr when that encoder or container cannot be opened. Silent on stderr.
  void* (*open_video)(const char* path, int fourcc, double fps, int width, int height);
  // One frame of width * height * 3 bytes, BGR.
  void (*write_video_frame)(void* video, const std::uint8_t* bgr, int width, int height);
  // Flushes and closes the file; the handle is gone after this.
  void (*close_video)(void* video);
  // A video file's frame count and FourCC as its container reports them; false when the file
  // cannot be opened as a video.
  bool (*probe_video)(const char* path, std::int64_t* frames, int* fourcc);
};

}  // namespace haif::media

// The module's one exported symbol.
extern "C" const haif::media::Backend* haif_media_backend();
