add_executable(jamdem
  analyze.cpp
  branch.cpp
  config.cpp
  describe.cpp
  furnas.cpp
  main.cpp
  regimes.cpp
  run.cpp
  sweep.cpp
)
target_link_libraries(jamdem PRIVATE jamdem::jamdem jamdem_flags CLI11::CLI11)

if(MPI_CXX_FOUND)
  target_link_libraries(jamdem PRIVATE MPI::MPI_CXX)
  target_compile_definitions(jamdem PRIVATE JAMDEM_HAVE_MPI)
endif()

install(TARGETS jamdem RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
