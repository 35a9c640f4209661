# flockxr_options: the language standard and warnings, given to every FlockXR target
# through target_link_libraries (no global flags).
add_library(flockxr_options INTERFACE)
add_library(flockxr::options ALIAS flockxr_options)
target_compile_features(flockxr_options INTERFACE cxx_std_20)
target_compile_options(flockxr_options INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor>)
