# fracture/: patch force -> bending / splitting tests -> new polygons, applied as one deferred batch.
# (sources land with issue 5)
add_library(icetank_fracture INTERFACE)
target_link_libraries(icetank_fracture INTERFACE icetank_solver)
