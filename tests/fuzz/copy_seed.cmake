# cmake -DIN=<file> -DOUT=<seed> -P copy_seed.cmake
# One seed from a real file, as it is (BASE_DIR, given to every seed script, is not needed).
configure_file("${IN}" "${OUT}" COPYONLY)
