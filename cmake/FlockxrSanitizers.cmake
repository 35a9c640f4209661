# Sanitizer and fuzzer builds, each in a build directory of its own (scripts/sanitize.sh,
# scripts/fuzz.sh); the default build has neither. The flags reach every FlockXR target
# through flockxr_options, never through global flags.
#
# FLOCKXR_SANITIZE: a -fsanitize= list for every FlockXR target, e.g. "address,undefined"
#   (build-asan/) or "thread" (build-tsan/). Errors halt the program (no recovery).
# FLOCKXR_BUILD_FUZZERS: the libFuzzer targets of tests/fuzz/ (clang only), with every
#   FlockXR library instrumented for coverage and built with ASan + UBSan.
set(FLOCKXR_SANITIZE "" CACHE STRING "Sanitizers for every FlockXR target (-fsanitize= list), e.g. address,undefined or thread")
option(FLOCKXR_BUILD_FUZZERS "Build the libFuzzer targets of tests/fuzz/ (clang; ASan + UBSan)" OFF)
option(FLOCKXR_FUZZ_TESTS "Register the short fuzz run (ctest label fuzz, builds build-fuzz/ with clang)" ON)
option(FLOCKXR_SANITIZER_TESTS "Register the sanitizer suites (ctest label sanitize, builds build-asan/ and build-tsan/)" ON)

if(FLOCKXR_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "FLOCKXR_BUILD_FUZZERS needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++ "
                        "-DCMAKE_C_COMPILER=clang, as scripts/fuzz.sh does")
  endif()
  if(NOT FLOCKXR_SANITIZE)
    set(FLOCKXR_SANITIZE "address,undefined")
  endif()
  # Coverage feedback in every FlockXR library; the fuzz targets link libFuzzer's main.
  target_compile_options(flockxr_options INTERFACE -fsanitize=fuzzer-no-link)
endif()

if(FLOCKXR_SANITIZE)
  target_compile_options(flockxr_options INTERFACE -fsanitize=${FLOCKXR_SANITIZE} -fno-sanitize-recover=all
    -fno-omit-frame-pointer)
  target_link_options(flockxr_options INTERFACE -fsanitize=${FLOCKXR_SANITIZE})
endif()
