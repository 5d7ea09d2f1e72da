# A project using meshtex as a user's would (docs/library.md): the installed
# package by default, or meshtex's source tree as a subproject with
# -DMESHTEX_SOURCE_DIR=PATH (add_subdirectory EXCLUDE_FROM_ALL: only what
# sphere-uv links is built; FetchContent does the same).
cmake_minimum_required(VERSION 3.25)
project(meshtex-consumer LANGUAGES CXX)

set(MESHTEX_SOURCE_DIR "" CACHE PATH "meshtex's source tree, built as a subproject instead of find_package")
if(MESHTEX_SOURCE_DIR)
  add_subdirectory(${MESHTEX_SOURCE_DIR} meshtex EXCLUDE_FROM_ALL)
else()
  find_package(meshtex 0.1 CONFIG REQUIRED)
endif()

add_executable(sphere-uv sphere_uv.cpp)
target_link_libraries(sphere-uv PRIVATE meshtex::meshtex)

# For tests/consumer/check.sh: every object of the static libmeshtex linked
# in, so a library missing from its link interface fails to link even where
# sphere-uv itself needs nothing from it.
option(CONSUMER_WHOLE_ARCHIVE "Also link sphere-uv-whole with all of libmeshtex.a" OFF)
if(CONSUMER_WHOLE_ARCHIVE)
  set(_static meshtex::meshtex)
  if(TARGET meshtex::meshtex_static)   # meshtex::meshtex is the shared library
    set(_static meshtex::meshtex_static)
  endif()
  add_executable(sphere-uv-whole sphere_uv.cpp)
  target_link_libraries(sphere-uv-whole PRIVATE $<LINK_LIBRARY:WHOLE_ARCHIVE,${_static}>)
endif()
