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
)
target_include_directories(haif_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(haif_core
  PUBLIC nlohmann_json::nlohmann_json spdlog::spdlog
  PRIVATE ${OpenCV_LIBS} OpenSSL::Crypto)
target_include_directories(haif_core SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
haif_target_defaults(haif_core)
