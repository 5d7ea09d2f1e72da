# One thin program per file: tools/meshtex-VERB.cpp becomes build/bin/meshtex-VERB.
file(GLOB _programs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/meshtex-*.cpp)
foreach(src IN LISTS _programs)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE meshtex CLI11::CLI11)
endforeach()
