# What `cmake --install` puts where (GNUInstallDirs), in two components that
# cpack makes into two Debian packages (MeshtexPackage.cmake):
#   runtime      the programs, the image codec, the manuals, libmeshtex.so.X.Y
#   development  the headers, libmeshtex.a, the libmeshtex.so link, the CMake
#                package (find_package(meshtex)) and meshtex.pc
# docs/library.md is the user's side of it.
include(CMakePackageConfigHelpers)

set(MESHTEX_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/meshtex)

install(TARGETS ${MESHTEX_PROGRAMS} RUNTIME COMPONENT runtime)
# Programs look for the codec relative to themselves (lib/io/image_loader.cpp).
install(TARGETS meshtex-image-codec LIBRARY DESTINATION ${MESHTEX_INSTALL_CODECDIR} COMPONENT runtime)
# Manuals gzipped as Debian policy asks (man reads them either way); -n
# leaves out the name and time, so the same page gives the same bytes.
file(GLOB _manuals CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/man/*.[17])
set(_gzipped_manuals)
foreach(page IN LISTS _manuals)
  get_filename_component(_name ${page} NAME)
  set(_gzipped ${PROJECT_BINARY_DIR}/man/${_name}.gz)
  add_custom_command(OUTPUT ${_gzipped}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${PROJECT_BINARY_DIR}/man
    COMMAND gzip -9n -c ${page} > ${_gzipped}
    DEPENDS ${page} VERBATIM)
  string(REGEX REPLACE ".*\\.([17])$" "\\1" _section ${_name})
  install(FILES ${_gzipped} DESTINATION ${CMAKE_INSTALL_MANDIR}/man${_section} COMPONENT runtime)
  list(APPEND _gzipped_manuals ${_gzipped})
endforeach()
add_custom_target(meshtex-manuals ALL DEPENDS ${_gzipped_manuals})
# The Debian copyright file (machine-readable format) and changelog, gzipped
# like the manuals, in each package's documentation directory.
set(_changelog ${PROJECT_BINARY_DIR}/changelog.gz)
add_custom_command(OUTPUT ${_changelog}
  COMMAND gzip -9n -c ${PROJECT_SOURCE_DIR}/cmake/changelog > ${_changelog}
  DEPENDS ${PROJECT_SOURCE_DIR}/cmake/changelog VERBATIM)
add_custom_target(meshtex-changelog ALL DEPENDS ${_changelog})
foreach(_component runtime development)
  set(_docdir ${CMAKE_INSTALL_DATAROOTDIR}/doc/meshtex)
  if(_component STREQUAL development)
    set(_docdir ${_docdir}-dev)
  endif()
  install(FILES ${PROJECT_SOURCE_DIR}/cmake/copyright ${_changelog} DESTINATION ${_docdir} COMPONENT ${_component})
endforeach()

# meshtex::meshtex is the shared library where one is built, and then the
# static one is meshtex::meshtex_static; otherwise it is the static one.
set(_libraries meshtex)
if(MESHTEX_SHARED)
  set_target_properties(meshtex PROPERTIES EXPORT_NAME meshtex_static)
  set_target_properties(meshtex_shared PROPERTIES EXPORT_NAME meshtex)
  list(APPEND _libraries meshtex_shared)
endif()
install(TARGETS ${_libraries} EXPORT meshtexTargets
  ARCHIVE COMPONENT development
  LIBRARY COMPONENT runtime NAMELINK_COMPONENT development)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/lib/include/meshtex
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT development)
install(FILES ${PROJECT_BINARY_DIR}/lib/include/meshtex/version.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/meshtex COMPONENT development)

# The CMake package: targets, the config that finds their dependencies, the
# find module it needs, and the version file. 0.x minor releases break the
# API, so only the same major and minor version is compatible.
install(EXPORT meshtexTargets NAMESPACE meshtex:: DESTINATION ${MESHTEX_INSTALL_CMAKEDIR}
  COMPONENT development)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/meshtexConfig.cmake.in
  ${PROJECT_BINARY_DIR}/meshtexConfig.cmake INSTALL_DESTINATION ${MESHTEX_INSTALL_CMAKEDIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/meshtexConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/meshtexConfig.cmake ${PROJECT_BINARY_DIR}/meshtexConfigVersion.cmake
  ${PROJECT_SOURCE_DIR}/cmake/FindMeshtexOpenSubdiv.cmake
  DESTINATION ${MESHTEX_INSTALL_CMAKEDIR} COMPONENT development)

# meshtex.pc. Its prefix is relative to the file itself, so an install moved
# elsewhere (cmake --install --prefix, a Debian package) still works. The
# libraries a static libmeshtex.a needs are public unless a shared library
# is installed too (then `pkg-config --static` lists them). OpenMesh,
# Embree, meshoptimizer and OpenSubdiv ship no .pc file on Debian 12: named here.
file(RELATIVE_PATH MESHTEX_PC_TO_PREFIX ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}/pkgconfig
  ${CMAKE_INSTALL_PREFIX})
string(REGEX REPLACE "/$" "" MESHTEX_PC_TO_PREFIX "${MESHTEX_PC_TO_PREFIX}")
set(_pc_requires "tbb draco tomlplusplus spng libdeflate zlib")
set(_pc_libs "-lOpenMeshCore -lembree3 -lmeshoptimizer -losdCPU -pthread")
if(MESHTEX_SHARED)
  set(MESHTEX_PC_REQUIRES "fmt")
  set(MESHTEX_PC_REQUIRES_PRIVATE "${_pc_requires}")
  set(MESHTEX_PC_LIBS "")
  set(MESHTEX_PC_LIBS_PRIVATE "${_pc_libs}")
else()
  set(MESHTEX_PC_REQUIRES "fmt ${_pc_requires}")
  set(MESHTEX_PC_REQUIRES_PRIVATE "")
  set(MESHTEX_PC_LIBS "${_pc_libs}")
  set(MESHTEX_PC_LIBS_PRIVATE "")
endif()
configure_file(${PROJECT_SOURCE_DIR}/cmake/meshtex.pc.in ${PROJECT_BINARY_DIR}/meshtex.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/meshtex.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig
  COMPONENT development)
