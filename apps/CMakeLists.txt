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
  cmd_view.cpp
  cmd_sweep.cpp
  cli_values.cpp
  view_files.cpp
  view_server.cpp
)
target_link_libraries(icetank PRIVATE icetank_library icetank_warnings icetank_sweep Threads::Threads)   # view server
if(TARGET MPI::MPI_CXX)
  target_link_libraries(icetank PRIVATE MPI::MPI_CXX)   # `icetank sweep` under mpirun (scenarios/sweep)
endif()
add_subdirectory(python)   # the Python module (pybind11), when its build dependencies are present
