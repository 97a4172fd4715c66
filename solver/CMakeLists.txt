# solver/: crushing limits -> graph-coloured projected Gauss-Seidel -> split-impulse position correction.
add_library(icetank_solver STATIC
  energy.cpp
)
target_link_libraries(icetank_solver PUBLIC icetank_collision PRIVATE icetank_warnings)
# Ice crushing constraint (Metrikin Sec. 5.2): patches, contact association, impulse limits.
target_sources(icetank_solver PRIVATE crushing_constraint.cpp)
# The contact load on the hull split by partner and hull region (issue 14, docs/output.md).
target_sources(icetank_solver PRIVATE hull_load_split.cpp)
# Contact solver (Metrikin Sec. 5.4, 5.6): graph-coloured PGS, friction, prismatic joint, split impulse.
target_sources(icetank_solver PRIVATE contact_solver.cpp apgd.cpp graph_colouring.cpp prismatic_joint.cpp split_impulse.cpp
                                      detail/solver_bodies.cpp detail/contact_rows.cpp detail/pgs_rows.cpp detail/neighbour_contacts.cpp)
# The settings it reads are plain types of kernels/types (scenario.hpp); it does not depend on io/.
