# `cpack -G DEB` in the build directory: two Debian packages from the
# install components (MeshtexInstall.cmake).
#   meshtex      programs, image codec, manuals, libmeshtex.so.X.Y; its
#                Depends are what dpkg-shlibdeps finds the binaries link
#                (libopenimageio2.4, libosdcpu3.5.0, libdraco7, ...)
#   meshtex-dev  headers, libmeshtex.a, CMake package, meshtex.pc; depends on
#                meshtex and the -dev packages meshtexConfig.cmake finds
# The package installs where the build was configured to (CMAKE_INSTALL_PREFIX,
# /usr for a system package: README.md), so the image codec's configured
# location (lib/io/image_loader.cpp) holds in the package too.
set(CPACK_PACKAGE_NAME meshtex)
set(CPACK_PACKAGE_VENDOR meshtex)
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "texture-mapping tools for 3D asset pipelines")
# Debian's description: the synopsis (at most 80 characters: cpack puts the
# summary above first), then the extended text.
set(_about "meshtex does the texture-mapping stage of 3D asset pipelines as small
command-line programs over one library: UV assignment (projections, surfaces
of revolution, atlases), subdivision and displacement, normal-map and
solid-texture baking, a software preview renderer, asset validation for CI,
and glTF or OBJ output with the maps bound.")
set(CPACK_DEBIAN_RUNTIME_DESCRIPTION "${_about}
This package holds the programs, their manuals and the shared library.")
set(CPACK_DEBIAN_DEVELOPMENT_DESCRIPTION "${_about}
This package holds the headers, the static library, the CMake package and
meshtex.pc.")
set(MESHTEX_PACKAGE_CONTACT "meshtex maintainers <maintainers@meshtex.invalid>"
  CACHE STRING "Maintainer field of the Debian packages")
set(CPACK_PACKAGE_CONTACT "${MESHTEX_PACKAGE_CONTACT}")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)

set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL runtime development)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
if(MESHTEX_SHARED)   # shlibs and the ldconfig trigger for libmeshtex.so.X.Y
  set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS ON)
  # Debian policy 8.1.1: a package with a shared library in the linker's
  # path activates the ldconfig trigger (cpack's postinst call alone is not it).
  set(CPACK_DEBIAN_RUNTIME_PACKAGE_CONTROL_EXTRA ${PROJECT_SOURCE_DIR}/cmake/triggers)
endif()
set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME meshtex)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_NAME meshtex-dev)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_SECTION libdevel)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_DEPENDS
  "meshtex (= ${PROJECT_VERSION}), libfmt-dev, libtbb-dev, libembree-dev, libopenmesh-dev, libdraco-dev, libmeshoptimizer-dev, libosd-dev, libtomlplusplus-dev")

include(CPack)
