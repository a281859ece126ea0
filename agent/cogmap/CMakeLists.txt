# The cognitive map: pose cells, view cells, the experience graph and the façade over them.
# Depends on haif_core only (no env, no LibTorch, no Boost); OpenCV draws the map picture.
add_library(haif_cogmap
  src/config.cpp
  src/pose_cells.cpp
  src/view_cells.cpp
  src/view_cells_file.cpp
  src/experience_map.cpp
  src/experience_map_file.cpp
  src/cognitive_map.cpp
  src/map_file.cpp
  src/map_json.cpp
  src/map_render.cpp
  src/synthetic_tour.cpp
)
target_include_directories(haif_cogmap PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(haif_cogmap PUBLIC haif_core PRIVATE opencv_core opencv_imgproc)
target_include_directories(haif_cogmap SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
haif_target_defaults(haif_cogmap)
