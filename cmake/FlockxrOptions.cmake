# flockxr_options: the language standard and warnings, given to every FlockXR target
# through target_link_libraries (no global flags).
add_library(flockxr_options INTERFACE)
add_library(flockxr::options ALIAS flockxr_options)
target_compile_features(flockxr_options INTERFACE cxx_std_20)
target_compile_options(flockxr_options INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor>)

# flockxr_add_core(<name> SOURCES <files...> [DEPENDS <public targets...>])
# One pure core: a static library flockxr_<name> (alias flockxr::<name>) whose headers are
# included as "<name>/core/...", with flockxr_options applied privately.
function(flockxr_add_core name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  add_library(flockxr_${name} ${ARG_SOURCES})
  add_library(flockxr::${name} ALIAS flockxr_${name})
  target_include_directories(flockxr_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_link_libraries(flockxr_${name} PUBLIC Eigen3::Eigen ${ARG_DEPENDS} PRIVATE flockxr::options)
endfunction()

# CAF 0.17.6 (Debian's libcaf-dev) ships no CMake config: imported targets caf::core, caf::io.
function(flockxr_find_caf)
  if(TARGET caf::core)
    return()
  endif()
  find_package(Threads REQUIRED)
  find_path(CAF_INCLUDE_DIR caf/all.hpp REQUIRED)
  find_library(CAF_CORE_LIBRARY caf_core REQUIRED)
  find_library(CAF_IO_LIBRARY caf_io REQUIRED)
  add_library(caf::core UNKNOWN IMPORTED GLOBAL)
  set_target_properties(caf::core PROPERTIES IMPORTED_LOCATION ${CAF_CORE_LIBRARY}
    INTERFACE_INCLUDE_DIRECTORIES ${CAF_INCLUDE_DIR} INTERFACE_LINK_LIBRARIES Threads::Threads)
  add_library(caf::io UNKNOWN IMPORTED GLOBAL)
  set_target_properties(caf::io PROPERTIES IMPORTED_LOCATION ${CAF_IO_LIBRARY}
    INTERFACE_LINK_LIBRARIES caf::core)
endfunction()

include(${CMAKE_CURRENT_LIST_DIR}/FlockxrSanitizers.cmake)
