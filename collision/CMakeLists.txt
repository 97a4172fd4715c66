# collision/: broad phase -> narrow phase -> contact manifolds (SoA); mesh-plane slicing of the hull (Embree).
add_library(icetank_collision STATIC
  contacts.cpp
)
target_link_libraries(icetank_collision PUBLIC icetank_kernels embree PRIVATE icetank_warnings)
# Mesh-plane slicing of the hull (Metrikin Sec. 5.2.1) and its Embree wrapper.
target_sources(icetank_collision PRIVATE hull_slicer.cpp detail/embree_scene.cpp)
target_sources(icetank_collision PRIVATE broad_phase.cpp broad_phase_boxes.cpp narrow_phase.cpp contact_cache.cpp detail/sat.cpp detail/manifold.cpp
                                          detail/piece_table.cpp)
