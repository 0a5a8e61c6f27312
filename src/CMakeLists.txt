configure_file(jamdem/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/jamdem/version.hpp)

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
  jamdem/dynamics/thread_views.cpp
  jamdem/dynamics/simulation.cpp
  jamdem/io/config.cpp
  jamdem/io/file_lock.cpp
  jamdem/io/lammps_data.cpp
  jamdem/io/lammps_dump.cpp
  jamdem/io/snapshot_writer.cpp
  jamdem/io/text_file.cpp
  jamdem/neighbor/brute_force.cpp
  jamdem/neighbor/hgrid.cpp
  jamdem/neighbor/spatial_order.cpp
  jamdem/neighbor/verlet_list.cpp
  jamdem/protocol/bidisperse.cpp
  jamdem/protocol/relaxation.cpp
  jamdem/protocol/run.cpp
  jamdem/protocol/static_state.cpp
  jamdem/protocol/sweep.cpp
  jamdem/state/initial_packing.cpp
)
add_library(jamdem::core ALIAS jamdem_core)
target_include_directories(jamdem_core PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}
  ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(jamdem_core PUBLIC fmt::fmt PRIVATE ZLIB::ZLIB tomlplusplus::tomlplusplus
  nlohmann_json::nlohmann_json)
target_link_libraries(jamdem_core PUBLIC jamdem_flags Threads::Threads)
# io/analysis_report.hpp returns nlohmann::json, so its users need the headers too.
target_link_libraries(jamdem_core PUBLIC nlohmann_json::nlohmann_json)
