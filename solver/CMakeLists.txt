# solver/: crushing limits -> graph-coloured projected Gauss-Seidel -> split-impulse position correction.
# (sources land with issue 4)
add_library(icetank_solver INTERFACE)
target_link_libraries(icetank_solver INTERFACE icetank_collision)
