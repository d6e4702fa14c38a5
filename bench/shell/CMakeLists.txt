# Benchmarks of the shell solver: element, assembly and the sparse solve.
if(TARGET benchmark::benchmark AND TARGET flexfly_model)
  add_executable(shell_bench shell_bench.cpp)
  target_link_libraries(shell_bench PRIVATE flexfly_shell flexfly_model flexfly_options benchmark::benchmark)
endif()
