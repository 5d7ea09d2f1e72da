# Fuzz targets, one per reader (docs/fuzzing.md). Each tests/fuzz/fuzz_<t>.cpp
# defines LLVMFuzzerTestOneInput over one reader of io.h; it links either
# with libFuzzer (MESHTEX_FUZZ=ON, clang) for coverage-guided long runs, or
# with our portable mutation driver (fuzz_driver.cpp) for the bounded run
# every CTest run makes (label `fuzz`). Both are meshtex-fuzz-<t> in
# build/bin; meshtex-fuzz-seeds writes the seed corpus for libFuzzer.
set(MESHTEX_FUZZ_TARGETS obj mtl ply off stl om drc gltf glb png image profile)

# The seeds and mutations, shared by every target (seeds need zlib for the
# PNG layouts our writer does not make).
add_library(meshtex_fuzz_support STATIC seed_corpus.cpp mutator.cpp)
target_link_libraries(meshtex_fuzz_support PUBLIC meshtex_image PRIVATE ZLIB::ZLIB)

add_executable(meshtex-fuzz-seeds seed_corpus_writer.cpp)
target_link_libraries(meshtex-fuzz-seeds PRIVATE meshtex_fuzz_support)

# Mutated inputs per bounded run. Under the sanitizers (CI's build-asan) a
# run is some 10 times slower per input and looks for more, so it gets the
# longer runs; the README's Release build keeps them short. Each target
# stays within a few seconds (docs/fuzzing.md has the measured times).
# The time limit of 2 s per input is for optimised code; the sanitizers
# slow the readers 3 to 10 times (and OpenImageIO's allocations more), so
# their build allows 10 s.
if(MESHTEX_SANITIZE)
  set(_iterations 3000)
  set(_time_limit 10)
else()
  set(_iterations 1000)
  set(_time_limit 2)
endif()

foreach(target IN LISTS MESHTEX_FUZZ_TARGETS)
  set(exe meshtex-fuzz-${target})
  if(MESHTEX_FUZZ)
    add_executable(${exe} fuzz_${target}.cpp)
    target_link_options(${exe} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(${exe} fuzz_${target}.cpp fuzz_driver.cpp)
    target_compile_definitions(${exe} PRIVATE MESHTEX_FUZZ_TARGET="${target}")
    set(_run --iterations ${_iterations} --time-limit ${_time_limit} --threads 2)
    # Every Draco decode runs in a child process (draco_decode.cpp), and a
    # damaged file may spend the child's CPU budget (0.5 s for the small
    # seeds) before it is refused: a fifth of the others' inputs.
    # OpenImageIO tries every reader on a nameless input: some 20 ms an
    # input under the sanitizers, so a third of the others' inputs keeps it
    # near 20 s there.
    if(target STREQUAL "image")
      math(EXPR _image_iterations "${_iterations} / 3")
      set(_run --iterations ${_image_iterations} --time-limit ${_time_limit} --threads 2)
    endif()
    if(target STREQUAL "drc")
      math(EXPR _drc_iterations "${_iterations} / 5")
      set(_run --iterations ${_drc_iterations} --time-limit ${_time_limit} --threads 2)
    endif()
    add_test(NAME fuzz.${target}
      COMMAND ${exe} ${_run} --findings ${CMAKE_CURRENT_BINARY_DIR}/findings)
    set_tests_properties(fuzz.${target} PROPERTIES LABELS fuzz TIMEOUT 300
      FIXTURES_REQUIRED fuzz_findings)
  endif()
  target_link_libraries(${exe} PRIVATE meshtex_fuzz_support)
endforeach()

if(NOT MESHTEX_FUZZ)
  add_test(NAME fuzz.findings_directory COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/findings)
  set_tests_properties(fuzz.findings_directory PROPERTIES FIXTURES_SETUP fuzz_findings LABELS fuzz)
endif()
