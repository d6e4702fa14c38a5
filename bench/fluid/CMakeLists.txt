# Benchmark of the fluid solver: a plain executable printing time per cell per work unit.
add_executable(flexfly_fluid_bench fluid_bench.cpp)
target_link_libraries(flexfly_fluid_bench PRIVATE flexfly_fluid flexfly_options)
