# io/: scenario XML and OBJ meshes in; CSV, HDF5 and XDMF out.
add_library(icetank_io INTERFACE)
target_link_libraries(icetank_io INTERFACE icetank_kernels)
