# Benchmarks: each module's folder under bench/ is added when it exists. They print their
# figures; timings never decide a test.
foreach(module fluid overset shell beam capture quasisteady)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
