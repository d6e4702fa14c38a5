# Benchmarks of the overset assembly: hole cutting and donor search of the revolving-wing grids.
if(TARGET benchmark::benchmark)
  add_executable(overset_bench overset_bench.cpp)
  target_link_libraries(overset_bench PRIVATE flexfly_overset benchmark::benchmark flexfly_options)
endif()
