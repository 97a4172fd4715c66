# scenarios/: ice fields, parametric hulls, ready-made scenes, and the simulation that assembles a scene
# from a scenario and steps it. Each concept appends its sources below.
set(ICETANK_SCENARIO_XML
  ${CMAKE_CURRENT_SOURCE_DIR}/xml/default.xml
)
set(_embed ${PROJECT_BINARY_DIR}/generated/icetank_builtin_scenarios.inc)
add_custom_command(OUTPUT ${_embed}
  COMMAND ${CMAKE_COMMAND} -DOUT=${_embed} "-DFILES=${ICETANK_SCENARIO_XML}" -P ${PROJECT_SOURCE_DIR}/cmake/EmbedScenarios.cmake
  DEPENDS ${ICETANK_SCENARIO_XML} ${PROJECT_SOURCE_DIR}/cmake/EmbedScenarios.cmake
  COMMENT "Embedding built-in scenarios")

add_library(icetank_scenarios STATIC
  builtin.cpp
  ${_embed}
)
target_link_libraries(icetank_scenarios PUBLIC icetank_io icetank_fracture CGAL::CGAL PRIVATE icetank_warnings)
