# Installs icetank as a CMake package, so a control-system project can embed it:
#   find_package(icetank REQUIRED)  target_link_libraries(app PRIVATE icetank::icetank)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(_icetank_targets icetank_options icetank_warnings icetank_kokkos icetank_hdf5
    icetank_kernels icetank_collision icetank_solver icetank_fracture icetank_io icetank_scenarios icetank_bench_scenes icetank_library)
install(TARGETS ${_icetank_targets} EXPORT icetankTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/icetank)
foreach(dir kernels collision solver fracture io scenarios)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/icetank/${dir}
          FILES_MATCHING PATTERN "*.hpp")
endforeach()
install(FILES ${PROJECT_BINARY_DIR}/generated/icetank_build_info.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/icetank)
install(TARGETS icetank RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The viewer page of `icetank view` beside the binary (issue 17, item 8): share/icetank/viewer, which the
# installed binary finds from its own location (ICETANK_VIEWER_RELATIVE_DIR, apps/CMakeLists.txt). Its
# three.js and h5wasm are the files the page loads from node_modules/ (present after `npm ci` in apps/viewer;
# without them the page is installed alone and `icetank view` says what to fetch).
set(_viewer ${PROJECT_SOURCE_DIR}/apps/viewer)
set(_viewer_dest ${CMAKE_INSTALL_DATADIR}/icetank/viewer)
install(FILES ${_viewer}/index.html ${_viewer}/viewer.js ${_viewer}/package.json ${_viewer}/package-lock.json
        DESTINATION ${_viewer_dest})
install(DIRECTORY ${_viewer}/node_modules/three/build ${_viewer}/node_modules/three/examples/jsm
        DESTINATION ${_viewer_dest}/node_modules/three OPTIONAL)
install(DIRECTORY ${_viewer}/node_modules/h5wasm/dist DESTINATION ${_viewer_dest}/node_modules/h5wasm OPTIONAL)
install(EXPORT icetankTargets NAMESPACE icetank:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/icetank)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/icetankConfig.cmake.in
  ${PROJECT_BINARY_DIR}/icetankConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/icetank)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/icetankConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/icetankConfig.cmake ${PROJECT_BINARY_DIR}/icetankConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/icetank)
