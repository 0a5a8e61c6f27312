find_package(GTest CONFIG REQUIRED)
include(GoogleTest)

# One GoogleTest binary per tier, each discovered test labelled with its tier:
#   unit      pieces alone (grid, lists, readers, analysis, threads): the fast tier, ctest -L unit
#   physics   the engine against closed forms, conservation laws and itself across threads
#   protocol  whole runs that jam
# The script tests carry cli, python and slow; fuzz targets (tests/fuzz) carry fuzz. The unit
# tests whose code path depends on the scheduler's timing (threads put to sleep, more threads
# than cores) carry timing instead of unit.
function(jamdem_gtest target)
  add_executable(${target} ${ARGN})
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${target} PRIVATE
    JAMDEM_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  target_link_libraries(${target} PRIVATE jamdem::jamdem jamdem_flags GTest::gtest_main)
endfunction()

set(timing_tests "ThreadTeam.ThreadsWakeFromSleep*:ThreadTeam.TeamsOnMoreThreadsThanCores*")
jamdem_gtest(jamdem_unit_tests
  unit/analysis_test.cpp
  unit/config_test.cpp
  unit/flush_denormals_test.cpp
  unit/force_schedule_test.cpp
  unit/fuzz_findings_test.cpp
  fuzz/targets.cpp
  unit/hgrid_test.cpp
  unit/initial_packing_test.cpp
  unit/lammps_data_test.cpp
  unit/lammps_dump_test.cpp
  unit/regime_test.cpp
  unit/text_file_test.cpp
  unit/thread_team_test.cpp
)
gtest_discover_tests(jamdem_unit_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "-${timing_tests}"
  PROPERTIES LABELS unit)
gtest_discover_tests(jamdem_unit_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "${timing_tests}"
  PROPERTIES LABELS timing)

jamdem_gtest(jamdem_physics_tests
  physics/collision_test.cpp
  physics/conservation_test.cpp
  physics/derivative_test.cpp
  physics/determinism_test.cpp
  physics/fire_test.cpp
)
gtest_discover_tests(jamdem_physics_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS physics)

jamdem_gtest(jamdem_protocol_tests
  protocol/adaptive_test.cpp
  protocol/run_test.cpp
  protocol/toy_protocol_test.cpp
)
gtest_discover_tests(jamdem_protocol_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS protocol)

# The CLI as a user meets it: exit codes and one-line errors.
add_test(NAME cli.errors_and_exit_codes
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_test.sh $<TARGET_FILE:jamdem>)

# jamdem run: bad configs, kill and resume.
add_test(NAME cli.run_errors_and_resume
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_test.sh $<TARGET_FILE:jamdem>
          ${PROJECT_SOURCE_DIR}/configs)

# Sixteen kinds of hostile input: exit code 2, one line, nothing written.
add_test(NAME cli.bad_input
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_input_test.sh $<TARGET_FILE:jamdem>)

# I/O failures: exit code 4 naming the file and the reason; a full disk; permissions.
add_test(NAME cli.io_errors
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/io_errors_test.sh $<TARGET_FILE:jamdem>
          ${PROJECT_SOURCE_DIR}/configs)

# Two processes on one run or sweep directory: the lock.
add_test(NAME cli.locked_directories
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/lock_test.sh $<TARGET_FILE:jamdem>
          ${PROJECT_SOURCE_DIR}/configs)

# Every example in configs/ runs (shrunk by overrides to seconds).
add_test(NAME cli.example_configs
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/configs_test.sh $<TARGET_FILE:jamdem>
          ${PROJECT_SOURCE_DIR}/configs)

# jamdem sweep: thread-count independence, kill and resume.
add_test(NAME cli.sweep_jobs_and_resume
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/sweep_test.sh $<TARGET_FILE:jamdem>
          ${PROJECT_SOURCE_DIR}/configs)

# The same sweep under mpirun on loopback must give the threaded run's tables.
if(MPI_CXX_FOUND AND MPIEXEC_EXECUTABLE)
  add_test(NAME cli.sweep_mpi
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/sweep_mpi_test.sh $<TARGET_FILE:jamdem>
            ${PROJECT_SOURCE_DIR}/configs ${MPIEXEC_EXECUTABLE})
endif()

# The plotting script (python/plot_sweep.py) on synthetic sweeps, with Debian's matplotlib.
add_test(NAME python.plot_sweep
  COMMAND /usr/bin/python3 -m unittest discover -s ${CMAKE_CURRENT_SOURCE_DIR}/python)
set_tests_properties(python.plot_sweep PROPERTIES LABELS python)

# jamdem and Debian's LAMMPS on the same state to round-off (scripts/setup.sh installs lammps).
add_executable(twin_steps lammps/twin_steps.cpp)
target_include_directories(twin_steps PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(twin_steps PRIVATE jamdem::jamdem jamdem_flags fmt::fmt)
find_program(LAMMPS_EXECUTABLE lmp)
if(LAMMPS_EXECUTABLE)
  add_test(NAME lammps.twin_steps
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/lammps/twin_test.sh $<TARGET_FILE:jamdem>
            $<TARGET_FILE:twin_steps> ${LAMMPS_EXECUTABLE} ${PROJECT_SOURCE_DIR}/configs)
else()
  message(WARNING "lmp (Debian package lammps) not found: the LAMMPS twin test is not registered; scripts/setup.sh installs it")
endif()

# Same start, two engines, a whole branch (minutes; label slow: ctest --preset slow).
if(LAMMPS_EXECUTABLE)
  foreach(case "mono;--size-ratio;1;--x-small;0" "bidisperse;--size-ratio;0.5;--x-small;0.5")
    list(GET case 0 name)
    list(SUBLIST case 1 -1 args)
    add_test(NAME validation.lammps_branch_${name}
      COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/validation/lammps_branch.py
              $<TARGET_FILE:jamdem> ${CMAKE_BINARY_DIR}/validation/${name} ${args}
              --lmp ${LAMMPS_EXECUTABLE})
    set_tests_properties(validation.lammps_branch_${name} PROPERTIES LABELS slow TIMEOUT 1800)
  endforeach()
endif()

# cmake --install into a temporary prefix; a consumer built with find_package and pkg-config.
# Not with sanitizers: their flags stay private, so a plain consumer cannot link such a build.
if(NOT (JAMDEM_SANITIZE OR JAMDEM_SANITIZE_THREAD))
  add_test(NAME install.consumer
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh ${CMAKE_BINARY_DIR}
            ${CMAKE_CURRENT_SOURCE_DIR}/install/consumer)
  set_tests_properties(install.consumer PROPERTIES TIMEOUT 900)
endif()

# The Python package (pytest; label python), on the build tree's package and CLI.
if(TARGET _jamdem)
  foreach(suite analysis files run snapshots examples)
    add_test(NAME python.${suite}
      COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider
              ${CMAKE_CURRENT_SOURCE_DIR}/package/test_${suite}.py)
    set_tests_properties(python.${suite} PROPERTIES LABELS python TIMEOUT 900
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;JAMDEM_CLI=$<TARGET_FILE:jamdem>")
  endforeach()
endif()
# Golden regression: short runs whose states.csv and timeseries.csv hash to committed values.
add_test(NAME cli.golden
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/golden_test.sh $<TARGET_FILE:jamdem>
          ${PROJECT_SOURCE_DIR}/configs ${CMAKE_CURRENT_SOURCE_DIR}/data/golden)

# Run directories of older jamdems (checkpoint formats 2 and 3): killed ones resume, a finished
# one is reported complete.
add_test(NAME cli.older_run_directories
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/compat_test.sh $<TARGET_FILE:jamdem>
          ${CMAKE_CURRENT_SOURCE_DIR}/data/compat)

# The committed results (results/paper) read back as complete for the sweep files that made them.
add_test(NAME cli.committed_results
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/committed_results_test.sh $<TARGET_FILE:jamdem>
          ${PROJECT_SOURCE_DIR})

# Every shell command in README.md and docs/ runs (shrunk) or is on the test's exemption list.
add_test(NAME cli.doc_commands
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/doc_commands_test.py
          $<TARGET_FILE:jamdem> ${PROJECT_SOURCE_DIR})

# docs/config.md's key table is generated by `jamdem config --list`; configs print and read back.
add_test(NAME cli.config_doc_table
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/config_doc_test.sh $<TARGET_FILE:jamdem>
          ${PROJECT_SOURCE_DIR})

# Each layer of src/jamdem includes only layers below it, as docs/ARCHITECTURE.md's table says.
add_test(NAME source.include_layers
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/source/include_layers_test.py
          ${PROJECT_SOURCE_DIR})
# Labels of the script tests by name: cli.* and python.*; the LAMMPS twin is a physics check.
get_property(script_tests DIRECTORY PROPERTY TESTS)
foreach(t IN LISTS script_tests)
  if(t MATCHES "^cli\\.")
    set_tests_properties(${t} PROPERTIES LABELS cli)
  elseif(t MATCHES "^python\\.")
    set_tests_properties(${t} PROPERTIES LABELS python)
  elseif(t MATCHES "^lammps\\.")
    set_tests_properties(${t} PROPERTIES LABELS physics)
  elseif(t MATCHES "^(install|source)\\.")
    string(REGEX REPLACE "\\..*" "" label ${t})
    set_tests_properties(${t} PROPERTIES LABELS ${label})
  endif()
endforeach()
