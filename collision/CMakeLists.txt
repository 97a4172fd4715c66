# collision/: broad phase -> narrow phase -> contact manifolds (SoA); mesh-plane slicing of the hull (Embree).
add_library(icetank_collision STATIC
  contacts.cpp
)
target_link_libraries(icetank_collision PUBLIC icetank_kernels embree PRIVATE icetank_warnings)
