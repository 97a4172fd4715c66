# fracture/: patch force -> bending / splitting tests -> new polygons, applied as one deferred batch.
add_library(icetank_fracture STATIC
  thresholds.cpp
  plate_formulas.cpp
  level_ice_resistance.cpp
  riska_resistance.cpp
  detail/crack_geometry.cpp
  detail/polygon_cleaning.cpp
  detail/cgal_polygons.cpp
  initiation.cpp
  splitting.cpp
  bending.cpp
  new_floes.cpp
  fracture_batch.cpp
  sheet_loads.cpp
)
target_link_libraries(icetank_fracture PUBLIC icetank_solver CGAL::CGAL PRIVATE icetank_warnings)
