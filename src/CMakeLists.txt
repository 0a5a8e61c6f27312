configure_file(jamdem/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/jamdem/version.hpp)
set(git_commit_source ${CMAKE_CURRENT_BINARY_DIR}/generated/git_commit.cpp)
add_custom_target(jamdem_git_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${git_commit_source}
          -P ${PROJECT_SOURCE_DIR}/cmake/git_commit.cmake
  BYPRODUCTS ${git_commit_source}
  COMMENT "git commit of the source tree")

add_library(jamdem_core
  jamdem/analysis/contacts.cpp
  jamdem/analysis/furnas.cpp
  jamdem/analysis/jamming.cpp
  jamdem/analysis/state_analysis.cpp
  jamdem/io/analysis_report.cpp
  jamdem/contact/regime.cpp
  jamdem/core/thread_team.cpp
  jamdem/dynamics/fire.cpp
  jamdem/dynamics/force_schedule.cpp
  jamdem/dynamics/particle_team.cpp
  jamdem/dynamics/thread_views.cpp
  jamdem/dynamics/simulation.cpp
  jamdem/io/config.cpp
  jamdem/io/config_schema.cpp
  jamdem/io/config_writer.cpp
  jamdem/io/file_lock.cpp
  jamdem/io/lammps_data.cpp
  jamdem/io/lammps_dump.cpp
  jamdem/io/snapshot_writer.cpp
  jamdem/io/text_file.cpp
  jamdem/neighbor/brute_force.cpp
  jamdem/neighbor/hgrid.cpp
  jamdem/neighbor/spatial_order.cpp
  jamdem/neighbor/verlet_list.cpp
  jamdem/protocol/adaptive_decompression.cpp
  jamdem/protocol/bidisperse.cpp
  jamdem/protocol/branch.cpp
  jamdem/protocol/branch_cursor.cpp
  jamdem/protocol/checkpoint.cpp
  jamdem/protocol/health.cpp
  jamdem/protocol/relaxation.cpp
  jamdem/protocol/resolved_run.cpp
  jamdem/protocol/run.cpp
  jamdem/protocol/run_directory.cpp
  jamdem/protocol/run_monitor.cpp
  jamdem/protocol/schedule.cpp
  jamdem/protocol/state_sampler.cpp
  jamdem/protocol/static_state.cpp
  jamdem/protocol/sweep.cpp
  jamdem/state/initial_packing.cpp
  ${git_commit_source}
)
add_dependencies(jamdem_core jamdem_git_commit)
add_library(jamdem::jamdem ALIAS jamdem_core)
# Installed as libjamdem.a and exported as jamdem::jamdem (the target keeps another name, as
# the CLI is the target `jamdem`). Position-independent so that the Python module (a shared
# object) can link it; -fno-semantic-interposition keeps the inlining of a non-PIC build.
set_target_properties(jamdem_core PROPERTIES EXPORT_NAME jamdem OUTPUT_NAME jamdem
                      POSITION_INDEPENDENT_CODE ON)
target_compile_options(jamdem_core PRIVATE -fno-semantic-interposition)
target_include_directories(jamdem_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# io/analysis_report.hpp returns nlohmann::json, so its users need the headers too.
target_link_libraries(jamdem_core PUBLIC fmt::fmt nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE ZLIB::ZLIB tomlplusplus::tomlplusplus $<BUILD_INTERFACE:jamdem_flags>)
# The public headers inline numerics (the pair loop of dynamics/pair_kernel.hpp, vectors, the box):
# compiled in a consumer without contraction they give the library's bits.
target_compile_options(jamdem_core PUBLIC -ffp-contract=off)

install(TARGETS jamdem_core EXPORT jamdemTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY jamdem/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/jamdem
  FILES_MATCHING PATTERN "*.hpp")
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/generated/jamdem/version.hpp
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/jamdem)
