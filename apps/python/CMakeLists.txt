# apps/python: the Python module `icetank` (pybind11 from Debian's pybind11-dev; numpy arrays). Built when
# pybind11 and the Python 3 development files are found (ICETANK_PYTHON); docs/python.md documents it.
find_package(Python3 COMPONENTS Interpreter Development)
find_package(pybind11 CONFIG QUIET)
option(ICETANK_PYTHON "Build the Python module (needs pybind11-dev and python3-dev)" ON)
if(NOT ICETANK_PYTHON OR ICETANK_SANITIZE)   # an instrumented module would need the sanitizer runtime preloaded
  return()
endif()
include(GNUInstallDirs)
if(NOT pybind11_FOUND OR NOT Python3_Development_FOUND)
  message(STATUS "icetank: Python module not built (pybind11-dev or python3-dev missing)")
  return()
endif()
pybind11_add_module(icetank_python MODULE module.cpp py_scenario.cpp py_simulation.cpp)
set_target_properties(icetank_python PROPERTIES OUTPUT_NAME icetank)
target_link_libraries(icetank_python PRIVATE icetank_library icetank_warnings)
# Installed beside Debian's own modules of this prefix (e.g. /usr/local/lib/python3/dist-packages).
install(TARGETS icetank_python LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages)
