# libFuzzer targets (preset fuzz: clang with -fsanitize=fuzzer,address,undefined). Each runs
# 60 s under `ctest -L fuzz`, starting from a seed corpus of the project's own files; what it
# finds lands in findings/ of the build directory, and each finding becomes a file of
# tests/data/fuzz/<target>/, replayed in the default suite (FuzzFindings.*).
set(fuzz_seconds 60 CACHE STRING "How long ctest runs each fuzz target [s]")
set(seeds_run_config ${PROJECT_SOURCE_DIR}/configs/quickstart.toml
    ${PROJECT_SOURCE_DIR}/configs/paper.toml ${PROJECT_SOURCE_DIR}/configs/energy_minimisation.toml
    ${PROJECT_SOURCE_DIR}/configs/restitution_hertz.toml)
set(seeds_sweep_config ${PROJECT_SOURCE_DIR}/configs/quick_diagram.toml
    ${PROJECT_SOURCE_DIR}/configs/paper_sweep.toml ${PROJECT_SOURCE_DIR}/configs/minimisation_sweep.toml)
set(seeds_lammps_dump ${PROJECT_SOURCE_DIR}/tests/data/lammps_scaled.dump)
set(seeds_lammps_data ${PROJECT_SOURCE_DIR}/tests/data/three_spheres.data
    ${PROJECT_SOURCE_DIR}/tests/data/truncated.data)
set(seeds_checkpoint "")
set(seeds_analysis "")

add_library(jamdem_fuzz_targets STATIC targets.cpp)
target_include_directories(jamdem_fuzz_targets PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(jamdem_fuzz_targets PUBLIC jamdem::core)

foreach(name run_config sweep_config lammps_dump lammps_data checkpoint analysis)
  add_executable(fuzz_${name} fuzz_main.cpp)
  target_compile_definitions(fuzz_${name} PRIVATE JAMDEM_FUZZ_TARGET=${name})
  target_link_libraries(fuzz_${name} PRIVATE jamdem_fuzz_targets)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  set(corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus/${name})
  set(seeds ${CMAKE_CURRENT_BINARY_DIR}/seeds/${name})
  file(MAKE_DIRECTORY ${corpus} ${seeds} ${CMAKE_CURRENT_BINARY_DIR}/findings)
  if(seeds_${name})
    file(COPY ${seeds_${name}} DESTINATION ${seeds})
  endif()
  # Past findings seed the corpus too, so that a regression shows at once.
  if(EXISTS ${PROJECT_SOURCE_DIR}/tests/data/fuzz/${name})
    file(COPY ${PROJECT_SOURCE_DIR}/tests/data/fuzz/${name}/ DESTINATION ${seeds})
  endif()
  add_test(NAME fuzz.${name}
    COMMAND fuzz_${name} -max_total_time=${fuzz_seconds} -timeout=10 -rss_limit_mb=2048
            -max_len=8192 -print_final_stats=1
            -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/findings/${name}- ${corpus} ${seeds})
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 300)
endforeach()
