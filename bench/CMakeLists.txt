find_package(benchmark CONFIG REQUIRED)
add_executable(jamdem_bench step_bench.cpp)
target_include_directories(jamdem_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(jamdem_bench PRIVATE
  JAMDEM_PEER_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/peers/lammps/data")
target_link_libraries(jamdem_bench PRIVATE jamdem::jamdem jamdem_flags benchmark::benchmark)
