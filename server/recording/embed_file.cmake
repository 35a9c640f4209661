# cmake -DINPUT=<file> -DOUTPUT=<file.cpp> -DFUNCTION=<qualified name> -P embed_file.cmake
# Writes a .cpp whose function returns the bytes of INPUT as a span (no xxd needed).
file(READ ${INPUT} hex HEX)
string(LENGTH "${hex}" length)
math(EXPR bytes "${length} / 2")
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," body "${hex}")
string(REGEX REPLACE "(0x..,0x..,0x..,0x..,0x..,0x..,0x..,0x..,0x..,0x..,0x..,0x..,0x..,0x..,0x..,0x..,)" "\\1\n" body "${body}")
file(WRITE ${OUTPUT} "// Generated from ${INPUT} by server/recording/embed_file.cmake: do not edit.\n"
  "#include \"recording/wire_schema.hpp\"\n\nnamespace {\nconst std::uint8_t kBytes[${bytes}] = {\n${body}};\n}  // namespace\n\n"
  "std::span<const std::uint8_t> ${FUNCTION}() { return {kBytes, sizeof kBytes}; }\n")
