# io/: scenario XML and OBJ meshes in; CSV, HDF5 and XDMF out. Each concept appends its sources below.
add_library(icetank_io STATIC
  input_file.cpp
)
target_link_libraries(icetank_io PUBLIC icetank_kernels pugixml::pugixml tinyobjloader::tinyobjloader icetank_hdf5
                      PRIVATE icetank_warnings)
# Input (scenario XML, floe files, OBJ meshes and their checks).
target_sources(icetank_io PRIVATE floe_file.cpp detail/text_number.cpp detail/input_path.cpp)
target_link_libraries(icetank_io PRIVATE CGAL::CGAL)
# Output (CSV, HDF5 result + reader, XDMF, PNG quick-look render).
target_sources(icetank_io PRIVATE csv_writer.cpp hdf5_file.cpp detail/hdf5_checked_read.cpp result_writer.cpp
                                  froude_scaling.cpp
                                  result_reader.cpp detail/result_layout.cpp xdmf_writer.cpp png_writer.cpp
                                  top_view_render.cpp)
target_link_libraries(icetank_io PRIVATE ZLIB::ZLIB CGAL::CGAL)
target_sources(icetank_io PRIVATE obj_mesh.cpp mesh_checks.cpp detail/obj_reader.cpp detail/convex_piece.cpp
               detail/obj_numbers.cpp)
# Checkpoints of a run (framing; the state itself comes from the stages).
target_sources(icetank_io PRIVATE checkpoint_file.cpp)
target_sources(icetank_io PRIVATE scenario_reader.cpp output_directory.cpp detail/xml_element.cpp detail/scenario_sections.cpp
               detail/scene_section.cpp detail/scenario_validation.cpp)
