# kernels/: world state (SoA buffers), the dispatch helper, geometry and per-body kernels
# (mass properties, fluid forces, gravity, thrust, integration).
add_library(icetank_kernels STATIC
  runtime.cpp
  math/orientation.cpp
  geometry/polygon.cpp
  geometry/triangle_mesh.cpp
  world/floes.cpp
  world/rigid_body.cpp
)
target_link_libraries(icetank_kernels
  PUBLIC icetank_options icetank_kokkos Eigen3::Eigen TBB::tbb
  PRIVATE icetank_warnings)
