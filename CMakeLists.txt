cmake_minimum_required(VERSION 3.25)
project(meshtex VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MESHTEX_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MESHTEX_TESTS "Build the tests" ON)
option(MESHTEX_BENCHMARKS "Build the benchmarks" ON)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

if(MESHTEX_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
add_compile_options(-Wall -Wextra)
# Link only the shared libraries a program really uses: OpenImageIO alone
# pulls in some 250 libraries, and loading them costs a mesh-only program
# most of its start-up time (Debian's linker does not default to this).
add_link_options(-Wl,--as-needed)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_SOURCE_DIR}/cmake)
include(MeshtexDependencies)

# The modules of libmeshtex in dependency order (docs/architecture.md, "Modules"):
# each has its sources in lib/<module>/ and its unit tests in tests/<module>/.
set(MESHTEX_MODULES core imageops io uv texture raster render bake subdiv displace normalmap check cli)

add_subdirectory(lib)
add_subdirectory(tools)
if(MESHTEX_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
