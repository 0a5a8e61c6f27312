add_executable(jamdem
  demo.cpp
  main.cpp
  regimes.cpp
  system_options.cpp
)
target_link_libraries(jamdem PRIVATE jamdem::core CLI11::CLI11)
