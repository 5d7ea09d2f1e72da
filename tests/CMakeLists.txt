find_package(GTest REQUIRED)
include(GoogleTest)

# The public test data lives beside the project (../shared/data); tests that
# use it skip with a message where it is absent, as in a user's clone.
set(MESHTEX_SHARED_DATA "${PROJECT_SOURCE_DIR}/../shared/data")

# One GoogleTest binary per module: tests/<module>/*.cpp -> meshtex-test-<module>.
# Each links meshtex_image, whose image codec loads only on first use.
foreach(module IN LISTS MESHTEX_MODULES)
  file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*.cpp)
  if(NOT _tests)
    continue()
  endif()
  add_executable(meshtex-test-${module} ${_tests})
  target_include_directories(meshtex-test-${module} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(meshtex-test-${module} PRIVATE meshtex meshtex_image GTest::gtest_main GTest::gmock)
  target_compile_definitions(meshtex-test-${module} PRIVATE
    MESHTEX_SHARED_DATA="${MESHTEX_SHARED_DATA}"
    MESHTEX_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    MESHTEX_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
  gtest_discover_tests(meshtex-test-${module} DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT 120)
endforeach()
if(TARGET meshtex-test-io)
  target_link_libraries(meshtex-test-io PRIVATE OpenMeshCore draco::draco meshoptimizer::meshoptimizer
    ZLIB::ZLIB PkgConfig::LIBDEFLATE ${CMAKE_DL_LIBS})   # test_png.cpp, test_deflate_blocks.cpp: zlib and
    # the codec module as independent decoders
endif()
if(TARGET meshtex-test-check)
  target_link_libraries(meshtex-test-check PRIVATE meshtex_image)   # check_files decodes images
endif()

# End-to-end tests: each tests/e2e/*.sh runs the real programs on real files
# and pipes. They get the program directory and the shared data directory.
# MESHTEX_SANITIZED tells the slowest ones (accuracy on real meshes) to run
# their smallest case only: under the sanitizers they look for memory errors.
file(GLOB _e2e CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/e2e/*.sh)
set(_sanitized 0)
if(MESHTEX_SANITIZE)
  set(_sanitized 1)
endif()
foreach(script IN LISTS _e2e)
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME e2e.${name} COMMAND bash ${script})
  set_tests_properties(e2e.${name} PROPERTIES
    TIMEOUT 300
    ENVIRONMENT "MESHTEX_BIN=${CMAKE_RUNTIME_OUTPUT_DIRECTORY};MESHTEX_SHARED_DATA=${MESHTEX_SHARED_DATA};MESHTEX_SOURCE=${PROJECT_SOURCE_DIR};MESHTEX_SANITIZED=${_sanitized}"
    SKIP_RETURN_CODE 77)
endforeach()
# The Slurm job scripts on a one-node cluster of this machine (slurm-wlm,
# munge): label `cluster`, so `ctest -LE cluster` leaves it out. It checks
# its own time limit (240 s) inside the ctest timeout.
set_tests_properties(e2e.cluster PROPERTIES LABELS cluster)

# The installed library and CMake package, and the source tree as a
# subproject, used by a project as a user's would (tests/consumer/).
if(MESHTEX_INSTALL)
  set(_consumer_flags "")
  if(MESHTEX_SANITIZE)
    set(_consumer_flags "-fsanitize=address,undefined")
  endif()
  foreach(mode find_package pkg_config subdirectory shared_config deb)
    add_test(NAME consumer.${mode}
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/consumer/check.sh ${mode} ${PROJECT_BINARY_DIR})
    set_tests_properties(consumer.${mode} PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77
      ENVIRONMENT "CXX=${CMAKE_CXX_COMPILER};MESHTEX_CONSUMER_FLAGS=${_consumer_flags}")
  endforeach()
endif()

# One fuzz target per reader; a bounded run of each is a test (label fuzz).
add_subdirectory(fuzz)

if(MESHTEX_BENCHMARKS)
  add_subdirectory(bench)
endif()
