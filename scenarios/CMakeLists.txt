# scenarios/: ice fields, ready-made scenes, and the simulation that assembles a scene and steps it.
add_library(icetank_scenarios INTERFACE)
target_link_libraries(icetank_scenarios INTERFACE icetank_io icetank_fracture)
