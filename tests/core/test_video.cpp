#include <filesystem>
#include <vector>

#include <catch2/catch.hpp>

#include "haif/core/error.hpp"
#include "haif/core/video.hpp"
#include "test_support.hpp"

using namespace haif;

namespace {

// A moving white square on a dark background: what a codec must carry from frame to frame.
std::vector<std::uint8_t> frame(int width, int height, int t) {
  std::vector<std::uint8_t> bgr(static_cast<std::size_t>(width) * height * 3, 30);
  for (int y = 20; y < 40; ++y)
    for (int x = 4 * t; x < 4 * t + 20 && x < width; ++x)
      for (int c = 0; c < 3; ++c) bgr[(static_cast<std::size_t>(y) * width + x) * 3 + c] = 250;
  return bgr;
}

std::string write_video(const std::string& path, VideoCodec* codec) {
  VideoWriter video(path, 10.0, 96, 64);
  for (int t = 0; t < 12; ++t) video.write_bgr(frame(96, 64, t).data());
  video.finish();
  *codec = video.codec();
  return video.path();
}

}  // namespace

TEST_CASE("video: .mp4 is H.264 and .webm is VP9, read back from the files", "[core][video]") {
  const std::filesystem::path dir = test::scratch_dir("core_video");
  VideoCodec codec{};
  // Debian's OpenCV has FFmpeg with libx264 and libvpx: browsers play both files.
  const std::string mp4 = write_video((dir / "a.mp4").string(), &codec);
  CHECK(mp4 == (dir / "a.mp4").string());
  CHECK(codec == VideoCodec::H264);
  CHECK(video_codec_of_file(mp4) == "h264");
  const std::string webm = write_video((dir / "b.webm").string(), &codec);
  CHECK(webm == (dir / "b.webm").string());
  CHECK(codec == VideoCodec::VP9);
  CHECK(video_codec_of_file(webm) == "vp9");
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) files += entry.is_regular_file();
  CHECK(files == 2);  // no partial file left
  CHECK(video_codec_of_file((dir / "missing.mp4").string()).empty());
  std::filesystem::remove_all(dir);
}

TEST_CASE("video: an unfinished video leaves no file behind", "[core][video]") {
  const std::filesystem::path dir = test::scratch_dir("core_video_unfinished");
  {
    VideoWriter video((dir / "c.mp4").string(), 10.0, 96, 64);
    video.write_bgr(frame(96, 64, 0).data());
  }
  CHECK(std::filesystem::is_empty(dir));
  VideoWriter finished((dir / "d.mp4").string(), 10.0, 96, 64);
  finished.write_bgr(frame(96, 64, 0).data());
  finished.finish();
  CHECK_THROWS_AS(finished.write_bgr(frame(96, 64, 1).data()), Error);
  CHECK_THROWS_WITH(VideoWriter((dir / "no_such_dir" / "e.mp4").string(), 10.0, 96, 64), Catch::Contains("no such folder"));
  std::filesystem::remove_all(dir);
}
