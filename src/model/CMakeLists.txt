# model/: wing planforms and meshes, body segments, wing kinematics (design notes 2-3).
add_library(flexfly_model
  src/polygon_moments.cpp
  src/planform.cpp
  src/planform_builders.cpp
  src/fourier_outline.cpp
  src/wing_mesh.cpp
  src/body.cpp
  src/fourier_series.cpp
  src/periodic_spline.cpp
  src/stroke_angles.cpp
  src/kinematics.cpp
  src/flusi_kinematics.cpp
  src/derivative_check.cpp
  src/verify.cpp
  src/model_io.cpp)
target_include_directories(flexfly_model PUBLIC include)
target_link_libraries(flexfly_model PUBLIC flexfly_core flexfly_io PkgConfig::TOMLPP
  PRIVATE flexfly_options)

flexfly_add_test(NAME model_tests
  SOURCES tests/planform_test.cpp tests/mesh_test.cpp tests/body_test.cpp
          tests/kinematics_test.cpp tests/flusi_test.cpp tests/model_io_test.cpp
  LIBS flexfly_model LABELS unit)
flexfly_add_test(NAME model_verify_tests SOURCES tests/verify_test.cpp
  LIBS flexfly_model LABELS verify)
