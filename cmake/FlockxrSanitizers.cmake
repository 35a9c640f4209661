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
  # UBSan's null and vptr checks report and go on, so that tests/sanitizers/ubsan.supp can
  # name what CAF 0.17's headers do (a non-recovering check ignores the suppressions);
  # UBSAN_OPTIONS=halt_on_error=1 still ends the program at the first report not suppressed.
  if(FLOCKXR_SANITIZE MATCHES "undefined")
    target_compile_options(flockxr_options INTERFACE -fsanitize-recover=null,vptr)
  endif()
  target_link_options(flockxr_options INTERFACE -fsanitize=${FLOCKXR_SANITIZE})
endif()

# FLOCKXR_CAF_SOURCE_DIR: CAF 0.17.6's source (scripts/sanitize.sh unpacks Debian's into
#   build-tsan/). With FLOCKXR_SANITIZE, libcaf_core is built from it under the same sanitizer
#   and replaces Debian's: ThreadSanitizer sees no synchronisation inside an uninstrumented
#   library, and reports every message that one actor hands another as a data race (333
#   reports in one run of the real scheduler's actor test with Debian's libcaf_core, none with
#   this one). Compiled against Debian's headers (their build_config.hpp), so that it matches
#   what every FlockXR target compiles against.
set(FLOCKXR_CAF_SOURCE_DIR "" CACHE PATH "CAF 0.17.6 source tree: build libcaf_core under FLOCKXR_SANITIZE instead of using Debian's")
if(FLOCKXR_CAF_SOURCE_DIR)
  if(NOT FLOCKXR_SANITIZE)
    message(FATAL_ERROR "FLOCKXR_CAF_SOURCE_DIR is for sanitizer builds (FLOCKXR_SANITIZE)")
  endif()
  find_package(Threads REQUIRED)
  find_path(CAF_INCLUDE_DIR caf/all.hpp REQUIRED)
  file(GLOB_RECURSE flockxr_caf_sources CONFIGURE_DEPENDS ${FLOCKXR_CAF_SOURCE_DIR}/libcaf_core/src/*.cpp)
  if(NOT flockxr_caf_sources)
    message(FATAL_ERROR "no libcaf_core/src/*.cpp under FLOCKXR_CAF_SOURCE_DIR=${FLOCKXR_CAF_SOURCE_DIR}")
  endif()
  add_library(flockxr_caf_core SHARED ${flockxr_caf_sources})
  target_include_directories(flockxr_caf_core SYSTEM PUBLIC ${CAF_INCLUDE_DIR})
  target_compile_features(flockxr_caf_core PRIVATE cxx_std_17)
  # Third-party code: its warnings are not ours to fix.
  target_compile_options(flockxr_caf_core PRIVATE -w -fsanitize=${FLOCKXR_SANITIZE} -fno-omit-frame-pointer)
  target_link_options(flockxr_caf_core PRIVATE -fsanitize=${FLOCKXR_SANITIZE})
  target_link_libraries(flockxr_caf_core PUBLIC Threads::Threads)
  set_target_properties(flockxr_caf_core PROPERTIES OUTPUT_NAME caf_core_sanitized)
  add_library(caf::core ALIAS flockxr_caf_core)  # flockxr_find_caf() keeps it
endif()
