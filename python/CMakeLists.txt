# The Python package jamdem: the pure-Python files of python/jamdem and the compiled module
# _jamdem, assembled in build/<preset>/python/jamdem (PYTHONPATH=build/release/python) and
# installed below the prefix in lib/python3.X/dist-packages, where Debian's /usr/bin/python3
# looks for /usr/local.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3 COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG)
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  message(WARNING "pybind11 or Python's headers not found: the Python module is not built; "
                  "scripts/setup.sh installs pybind11-dev and python3-dev")
  return()
endif()

set(JAMDEM_PYTHON_INSTALL_DIR
  "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages"
  CACHE STRING "where cmake --install puts the Python package, below the prefix")
set(package ${CMAKE_CURRENT_BINARY_DIR}/jamdem)

pybind11_add_module(_jamdem NO_EXTRAS module.cpp)
target_link_libraries(_jamdem PRIVATE jamdem::jamdem jamdem_flags)
set_target_properties(_jamdem PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${package}
                      CXX_VISIBILITY_PRESET hidden)

set(sources __init__.py _config.py finite_size.py gsd.py lines.py plot.py points.py)
foreach(f IN LISTS sources)
  configure_file(jamdem/${f} ${package}/${f} COPYONLY)
endforeach()

# The git commit of the build, for jamdem.__version__; rewritten only when it changes.
add_custom_target(jamdem_python_commit ALL
  COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DOUTPUT=${package}/_commit.py
          -P ${CMAKE_CURRENT_SOURCE_DIR}/commit.cmake
  BYPRODUCTS ${package}/_commit.py
  COMMENT "jamdem Python package: git commit")

install(DIRECTORY ${package} DESTINATION ${JAMDEM_PYTHON_INSTALL_DIR}
  PATTERN __pycache__ EXCLUDE)
