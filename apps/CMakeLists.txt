# apps/: the `icetank` command line, one sub-command per file.
add_executable(icetank
  main.cpp
  cmd_run.cpp
  cmd_check.cpp
  cmd_info.cpp
  cmd_mesh.cpp
  cmd_mesh_hull.cpp
  cmd_field.cpp
  cmd_render.cpp
  movie_encoder.cpp
  cmd_view.cpp
  cmd_sweep.cpp
  cmd_scale.cpp
  cli_values.cpp
  command_help.cpp
  progress_line.cpp
  view_files.cpp
  view_server.cpp
)
# Where an installed icetank finds the viewer page, relative to its own folder (cmake/IcetankInstall.cmake).
include(GNUInstallDirs)
file(RELATIVE_PATH _viewer_relative ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_DATADIR}/icetank/viewer)
set_source_files_properties(cmd_view.cpp PROPERTIES COMPILE_DEFINITIONS ICETANK_VIEWER_RELATIVE_DIR="${_viewer_relative}")
target_link_libraries(icetank PRIVATE icetank_library icetank_warnings icetank_sweep Threads::Threads)   # view server
if(TARGET MPI::MPI_CXX)
  target_link_libraries(icetank PRIVATE MPI::MPI_CXX)   # `icetank sweep` under mpirun (scenarios/sweep)
endif()
add_subdirectory(python)   # the Python module (pybind11), when its build dependencies are present
