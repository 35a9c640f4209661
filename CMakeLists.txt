cmake_minimum_required(VERSION 3.25)
project(flockxr VERSION 0.1.0 LANGUAGES CXX)

option(FLOCKXR_BUILD_TESTS "Build the doctest unit tests and register them with ctest" ON)
option(FLOCKXR_BUILD_BENCH "Build flockxr-bench (Google Benchmark)" ON)
option(FLOCKXR_BUILD_WEB "Build the WebXR client (npm packages installed by scripts/install-deps.sh)" ON)
option(FLOCKXR_BUILD_BROWSER_TESTS "Register the headless-Chromium browser tests (needs FLOCKXR_BUILD_WEB)" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(FLOCKXR_CCACHE ccache)
if(FLOCKXR_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${FLOCKXR_CCACHE}")
endif()

include(cmake/FlockxrOptions.cmake)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(octomap REQUIRED)
find_package(FlatBuffers REQUIRED CONFIG)
find_package(spdlog 1.10 REQUIRED)  # the one logger's back end (actors/common/log/)

if(FLOCKXR_BUILD_TESTS)
  enable_testing()
  find_package(doctest REQUIRED)
  include(doctest)
endif()

# Where the built web client lands; flockxr-server serves it from there by default.
set(FLOCKXR_WEB_DIST ${PROJECT_BINARY_DIR}/webxr/dist)
set(FLOCKXR_WEB_TEST_DIST ${PROJECT_BINARY_DIR}/webxr/dist-test)  # with the test hooks, for the browser tests
if(FLOCKXR_BUILD_WEB)
  add_subdirectory(webxr)
endif()
add_subdirectory(actors)
add_subdirectory(server)
add_subdirectory(clients)
if(FLOCKXR_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
if(FLOCKXR_BUILD_TESTS)
  add_subdirectory(tests)
endif()
