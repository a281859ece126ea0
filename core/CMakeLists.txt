add_library(haif_core
  src/config.cpp
  src/hash.cpp
  src/image.cpp
  src/image_draw.cpp
  src/image_io.cpp
  src/knobs.cpp
  src/files.cpp
  src/logging.cpp
  src/output_lock.cpp
  src/process.cpp
  src/progress.cpp
  src/rng.cpp
  src/stop.cpp
  src/video.cpp
  src/media/module.cpp
)
target_include_directories(haif_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# OpenCV's image codecs and video I/O live in the media module below, loaded on first use: linked
# here they cost every process ~0.17 s to load ~230 libraries (src/media/backend.hpp).
target_link_libraries(haif_core
  PUBLIC nlohmann_json::nlohmann_json spdlog::spdlog
  PRIVATE opencv_core opencv_imgproc OpenSSL::Crypto ${CMAKE_DL_LIBS})
target_include_directories(haif_core SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
# The build folder, where the module's loader looks when nothing beside the binary holds it (the
# test binaries and the Python module live in sub-folders). Only this file carries the path.
set_source_files_properties(src/media/module.cpp PROPERTIES COMPILE_DEFINITIONS HAIF_MEDIA_MODULE_DIR="${PROJECT_BINARY_DIR}")

add_library(haif_media MODULE src/media/opencv_media.cpp)
target_include_directories(haif_media PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_include_directories(haif_media SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(haif_media PRIVATE opencv_videoio opencv_imgcodecs opencv_imgproc opencv_core)
set_target_properties(haif_media PROPERTIES PREFIX "lib" OUTPUT_NAME haif_media LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
haif_target_defaults(haif_media)
# Whatever links haif_core gets the module built with it.
add_dependencies(haif_core haif_media)
haif_target_defaults(haif_core)
