# kernels/: the data layer and the first stage. Data: world/ (SoA floe buffers, rigid bodies, level ice,
# checkpoint state, the validation pass) and types/ (scenario settings, step records and events, the input
# error); tools every stage uses: the dispatch layer (parallel.hpp), assertions, geometry, math, mass
# properties. The stage: dynamics/ (fluid forces, gravity and thrust, time integration).
add_library(icetank_kernels STATIC
  runtime.cpp
  math/orientation.cpp
  geometry/polygon.cpp
  geometry/triangle_mesh.cpp
  world/floes.cpp
  world/rigid_body.cpp
  world/world_state.cpp
  world/world_validation.cpp
  types/input_error.cpp
)
target_link_libraries(icetank_kernels
  PUBLIC icetank_options icetank_kokkos Eigen3::Eigen TBB::tbb
  PRIVATE icetank_warnings)
# Mass properties of closed meshes (Sec. 4.1).
target_sources(icetank_kernels PRIVATE mass_properties.cpp)
# Fluid forces (Sec. 5.3.1), gravity and thrust (Sec. 5.3), time integration (Sec. 5.6).
target_sources(icetank_kernels PRIVATE dynamics/fluid_forces.cpp dynamics/external_loads.cpp dynamics/integrate.cpp)
