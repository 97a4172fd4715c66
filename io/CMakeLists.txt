# io/: scenario XML and OBJ meshes in; CSV, HDF5 and XDMF out. Each concept appends its sources below.
add_library(icetank_io STATIC
  input_error.cpp
)
target_link_libraries(icetank_io PUBLIC icetank_kernels pugixml::pugixml tinyobjloader::tinyobjloader icetank_hdf5
                      PRIVATE icetank_warnings)
