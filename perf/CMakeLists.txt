# perf/: one benchmark driver per stage plus the whole step; figures in perf/RESULTS.md.
# icetank_add_benchmark(NAME SOURCES...): an executable linking the whole library.
function(icetank_add_benchmark name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE icetank_library icetank_warnings)
endfunction()
# Output throughput needs only the io library (no simulation stages).
add_executable(hdf5_bench hdf5_bench.cpp)
target_link_libraries(hdf5_bench PRIVATE icetank_io icetank_warnings)
icetank_add_benchmark(icefield_bench icefield_bench.cpp)
icetank_add_benchmark(slicing_bench slicing_bench.cpp)
icetank_add_benchmark(fracture_bench fracture_bench.cpp)
icetank_add_benchmark(fluid_bench fluid_bench.cpp)
icetank_add_benchmark(broad_phase_bench broad_phase_bench.cpp)
icetank_add_benchmark(narrow_phase_bench narrow_phase_bench.cpp)
icetank_add_benchmark(solver_bench solver_bench.cpp)
icetank_add_benchmark(colouring_bench colouring_bench.cpp)
# Issue 7 (performance harness): whole-step drivers and the callgrind regression-gate workloads.
icetank_add_benchmark(step_bench step_bench.cpp)
icetank_add_benchmark(scene_step_bench scaling/scene_step_bench.cpp)
icetank_add_benchmark(gate_workloads gate/gate_workloads.cpp)
target_compile_definitions(gate_workloads PRIVATE ICETANK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")   # perf/gate/ data
icetank_add_benchmark(jammed_bench jammed_bench.cpp)   # issue 20: jammed, contact-dominated fields
icetank_add_benchmark(frozen_state_convergence frozen_state_convergence.cpp)   # issue 13: tolerance vs load, chaos out
target_link_libraries(frozen_state_convergence PRIVATE icetank_sweep)   # sweepPercentile
