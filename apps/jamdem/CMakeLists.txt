add_executable(jamdem
  analyze.cpp
  furnas.cpp
  main.cpp
  regimes.cpp
  run.cpp
  sweep.cpp
  system_options.cpp
)
target_link_libraries(jamdem PRIVATE jamdem::core CLI11::CLI11)
