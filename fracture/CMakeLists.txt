# fracture/: patch force -> bending / splitting tests -> new polygons, applied as one deferred batch.
add_library(icetank_fracture STATIC
  thresholds.cpp
)
target_link_libraries(icetank_fracture PUBLIC icetank_solver CGAL::CGAL PRIVATE icetank_warnings)
