# Needs the LibTorch layer; a HAIF_WITH_TORCH=OFF build has no haif_models and skips this folder.
if(NOT TARGET haif_models)
  return()
endif()
haif_add_torch_tests(
  SOURCES test_gaussian.cpp test_egocentric_model.cpp test_allocentric_model.cpp test_shipped_weights.cpp
  LIBS haif_models)
