add_library(flexfly_io
  src/csv.cpp
  src/vtk.cpp
  src/schema.cpp
  src/case.cpp
  src/text.cpp
  src/input_file.cpp
  src/output_file.cpp
  src/output_folder.cpp)
target_include_directories(flexfly_io PUBLIC include)
target_link_libraries(flexfly_io PUBLIC flexfly_core PkgConfig::TOMLPP PRIVATE flexfly_options)

flexfly_add_test(NAME io_tests SOURCES tests/csv_test.cpp tests/vtk_test.cpp
  tests/case_test.cpp tests/text_test.cpp tests/output_file_test.cpp LIBS flexfly_io LABELS unit)
