# scenarios/sweep: `icetank sweep` (docs/sweep.md) — description reader, run expansion, run executors (one
# run in-process, J child processes, MPI work queue) and the summary. Its own library so that MPI stays out
# of the core: only this target and the icetank executable link MPI, and only when CMake finds it.
add_library(icetank_sweep STATIC
  sweep_description.cpp
  sweep_plan.cpp
  run_task.cpp
  local_executor.cpp
  mpi_executor.cpp
  sweep_summary.cpp
)
target_link_libraries(icetank_sweep PUBLIC icetank_scenarios PRIVATE pugixml::pugixml icetank_warnings)
if(TARGET MPI::MPI_CXX)
  target_link_libraries(icetank_sweep PRIVATE MPI::MPI_CXX)
  target_compile_definitions(icetank_sweep PRIVATE ICETANK_HAVE_MPI=1)
endif()
