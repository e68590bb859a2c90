# cmake --install: the public headers (include/lucid/), the libraries, the
# CMake package (find_package(Lucid CONFIG)) and pkg-config files. Nothing
# else: no tests, benchmarks, examples or tools.
include(CMakePackageConfigHelpers)

get_property(lucid_libraries GLOBAL PROPERTY LUCID_LIBRARIES)
install(TARGETS ${lucid_libraries} lucid
  EXPORT LucidTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/lucid ${PROJECT_BINARY_DIR}/include/lucid
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  FILES_MATCHING PATTERN "*.hpp")

set(lucid_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/Lucid)
install(EXPORT LucidTargets NAMESPACE Lucid:: DESTINATION ${lucid_cmake_dir})
configure_package_config_file(cmake/LucidConfig.cmake.in
  ${PROJECT_BINARY_DIR}/LucidConfig.cmake INSTALL_DESTINATION ${lucid_cmake_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/LucidConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)  # 0.x: a minor version may break the API
install(FILES ${PROJECT_BINARY_DIR}/LucidConfig.cmake ${PROJECT_BINARY_DIR}/LucidConfigVersion.cmake
  DESTINATION ${lucid_cmake_dir})

# pkg-config: lucid (text, gfx, ui, widgets) and lucid-glfw (the adapter).
# Static libraries need their dependencies' libraries on the link line, so
# epoxy, fontconfig, HarfBuzz and ICU are public requirements unless Lucid is shared.
if(BUILD_SHARED_LIBS)
  set(LUCID_PC_REQUIRES "")
  set(LUCID_PC_REQUIRES_PRIVATE "epoxy fontconfig harfbuzz icu-uc")
else()
  set(LUCID_PC_REQUIRES "epoxy fontconfig harfbuzz icu-uc")
  set(LUCID_PC_REQUIRES_PRIVATE "")
endif()
foreach(pc lucid lucid-glfw)
  configure_file(cmake/${pc}.pc.in ${PROJECT_BINARY_DIR}/${pc}.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/${pc}.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
endforeach()
