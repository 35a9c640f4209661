# cmake -DIN=<scenario.yaml> -DOUT=<seed> -DBASE_DIR=<its folder> -P scenario_seed.cmake
# One seed of the scenario fuzzer from a real scenario file: the file as it is, but for its
# `base:`, made absolute (the fuzzer parses its input as "fuzz.yaml", whose folder is the
# working directory's), so that a derived scenario's seed merges its real base.
file(READ "${IN}" text)
string(REGEX REPLACE "(^|\n)base:[ \t]*([^ \t\n#/][^ \t\n#]*)" "\\1base: ${BASE_DIR}/\\2" text "${text}")
file(WRITE "${OUT}" "${text}")
