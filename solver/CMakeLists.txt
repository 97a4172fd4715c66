# solver/: crushing limits -> graph-coloured projected Gauss-Seidel -> split-impulse position correction.
add_library(icetank_solver STATIC
  energy.cpp
)
target_link_libraries(icetank_solver PUBLIC icetank_collision PRIVATE icetank_warnings)
