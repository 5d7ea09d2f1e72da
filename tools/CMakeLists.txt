# One thin program per file: tools/meshtex-VERB.cpp becomes build/bin/meshtex-VERB.
# Every program links meshtex_image (libmeshtex and the codec module): the
# codec (OpenImageIO) loads only when a program first reads or writes an
# image, and the static archive adds nothing to a program that never calls
# it, so mesh-only programs keep their size and start-up time.
file(GLOB _programs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/meshtex-*.cpp)
set(_names)
foreach(src IN LISTS _programs)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE meshtex meshtex_image CLI11::CLI11)
  list(APPEND _names ${name})
endforeach()
set(MESHTEX_PROGRAMS ${_names} PARENT_SCOPE)   # for cmake/MeshtexInstall.cmake
