cmake_minimum_required(VERSION 3.25)
project(meshtex VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MESHTEX_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# The fuzz targets (tests/fuzz) with clang's libFuzzer instead of our portable
# driver, everything built with coverage and the sanitizers (docs/fuzzing.md).
option(MESHTEX_FUZZ "Build the fuzz targets with libFuzzer (clang only)" OFF)
# As a subproject (add_subdirectory, FetchContent) meshtex builds only the
# library and the programs, and installs nothing unless asked.
option(MESHTEX_TESTS "Build the tests" ${PROJECT_IS_TOP_LEVEL})
option(MESHTEX_BENCHMARKS "Build the benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(MESHTEX_INSTALL "Install the programs, library, headers and CMake package" ${PROJECT_IS_TOP_LEVEL})
# The shared libmeshtex.so is built from the static library's objects, which
# then need -fPIC; the package build turns it on (docs/library.md).
option(MESHTEX_SHARED "Also build libmeshtex as a shared library (meshtex::meshtex)" ${BUILD_SHARED_LIBS})

# The programs and the image codec they load from beside them; a parent
# project that puts its executables elsewhere gets the codec there too.
if(NOT CMAKE_RUNTIME_OUTPUT_DIRECTORY)
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
endif()
include(GNUInstallDirs)
# The image codec's directory once installed (lib/CMakeLists.txt, MeshtexInstall.cmake).
set(MESHTEX_INSTALL_CODECDIR ${CMAKE_INSTALL_LIBDIR}/meshtex)

if(MESHTEX_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(MESHTEX_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "MESHTEX_FUZZ needs clang's libFuzzer: configure with CXX=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
add_compile_options(-Wall -Wextra)
# Link only the shared libraries a program really uses: OpenImageIO alone
# pulls in some 250 libraries, and loading them costs a mesh-only program
# most of its start-up time (Debian's linker does not default to this).
add_link_options(-Wl,--as-needed)

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(MeshtexDependencies)

# The modules of libmeshtex in dependency order (docs/architecture.md, "Modules"):
# each has its sources in lib/<module>/ and its unit tests in tests/<module>/.
set(MESHTEX_MODULES core imageops io uv texture raster raycast render subdiv displace normalmap bake check cli)

add_subdirectory(lib)
add_subdirectory(tools)
if(MESHTEX_INSTALL)
  include(MeshtexInstall)
  include(MeshtexPackage)
endif()
if(MESHTEX_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
