# collision/: broad phase -> narrow phase -> contact manifolds (SoA); mesh-plane slicing of the hull.
add_library(icetank_collision STATIC
  contacts.cpp
)
target_link_libraries(icetank_collision PUBLIC icetank_kernels PRIVATE icetank_warnings)
