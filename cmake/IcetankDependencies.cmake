# Every third-party dependency of icetank is found here, and only here (Debian 12 packages).
find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(pugixml REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(embree 3 REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C CXX)
find_package(ZLIB REQUIRED)            # PNG quick-look pictures (deflate + crc32); HDF5 depends on it anyway
find_package(CGAL REQUIRED)
find_package(MPI COMPONENTS CXX)       # optional: `icetank sweep` across ranks

# Kokkos: prefer a full Kokkos install (may have OpenMP/CUDA); fall back to Debian's Trilinos Kokkos,
# whose Kokkos::kokkos target points at a missing include directory (docs/architecture.md, "Platform"). We repair it
# in one place: icetank_kokkos is what every target links.
add_library(icetank_kokkos INTERFACE)
find_package(Kokkos QUIET CONFIG)
set(_icetank_kokkos_ok FALSE)
if(Kokkos_FOUND AND TARGET Kokkos::kokkos)
  get_target_property(_kk_inc Kokkos::kokkos INTERFACE_INCLUDE_DIRECTORIES)
  set(_icetank_kokkos_ok TRUE)
  foreach(_d IN LISTS _kk_inc)
    if(NOT _d MATCHES "\\$<" AND NOT EXISTS "${_d}")
      set(_icetank_kokkos_ok FALSE)
    endif()
  endforeach()
endif()
if(_icetank_kokkos_ok)
  target_link_libraries(icetank_kokkos INTERFACE Kokkos::kokkos)
  message(STATUS "icetank: Kokkos from Kokkos::kokkos")
else()
  find_package(KokkosCore REQUIRED CONFIG)
  find_path(ICETANK_KOKKOS_INCLUDE_DIR Kokkos_Core.hpp PATHS /usr/include/trilinos REQUIRED)
  find_library(ICETANK_KOKKOSCORE_LIB NAMES trilinos_kokkoscore kokkoscore REQUIRED)
  target_include_directories(icetank_kokkos SYSTEM INTERFACE ${ICETANK_KOKKOS_INCLUDE_DIR})
  target_link_libraries(icetank_kokkos INTERFACE ${ICETANK_KOKKOSCORE_LIB} ${CMAKE_DL_LIBS} Threads::Threads)
  message(STATUS "icetank: Kokkos from Debian Trilinos (${ICETANK_KOKKOSCORE_LIB}, include ${ICETANK_KOKKOS_INCLUDE_DIR})")
endif()

# HDF5 as one target (the FindHDF5 module gives variables).
add_library(icetank_hdf5 INTERFACE)
target_include_directories(icetank_hdf5 SYSTEM INTERFACE ${HDF5_INCLUDE_DIRS})
target_link_libraries(icetank_hdf5 INTERFACE ${HDF5_CXX_LIBRARIES} ${HDF5_C_LIBRARIES})
target_compile_definitions(icetank_hdf5 INTERFACE ${HDF5_DEFINITIONS})

if(ICETANK_BUILD_TESTS)
  find_package(Catch2 2 REQUIRED)
  include(Catch)
endif()
