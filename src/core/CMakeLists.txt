add_library(flexfly_core
  src/error.cpp
  src/log.cpp
  src/progress.cpp
  src/rotation.cpp
  src/check.cpp
  src/scales.cpp
  src/paths.cpp
  src/time_series.cpp)
set_source_files_properties(src/paths.cpp PROPERTIES
  COMPILE_DEFINITIONS FLEXFLY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(flexfly_core PUBLIC include)
target_link_libraries(flexfly_core PUBLIC Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json
  OpenMP::OpenMP_CXX PRIVATE flexfly_options)

flexfly_add_test(NAME core_tests SOURCES tests/rotation_test.cpp tests/check_test.cpp
  tests/scales_test.cpp tests/newton_test.cpp LIBS flexfly_core LABELS unit)
