# cmake -DSPV=in.spv -DOUT=out.cpp -DSYMBOL=c_name -DNAME=file.vert -P EmbedSpirv.cmake
# Turns one SPIR-V binary into a C++ source holding its words (SPIR-V is little-endian words;
# every machine motorka targets is little-endian, and the magic number is checked at load time).
file(READ "${SPV}" hex HEX)
string(LENGTH "${hex}" hex_len)
math(EXPR rem "${hex_len} % 8")
if(NOT rem EQUAL 0 OR hex_len EQUAL 0)
  message(FATAL_ERROR "${SPV}: not a whole number of 32-bit words")
endif()
# Each word: 4 little-endian bytes -> 0xDDCCBBAA.
string(REGEX REPLACE "(..)(..)(..)(..)" "0x\\4\\3\\2\\1u," words "${hex}")
string(REGEX REPLACE "((0x[0-9a-f]+u,){8})" "\\1\n  " words "${words}")
file(WRITE "${OUT}.tmp"
"// Generated from ${NAME} by EmbedSpirv.cmake.
#include \"gpu/embedded_shaders.hpp\"
namespace motorka::shaders {
static const uint32_t words_${SYMBOL}[] = {
  ${words}
};
extern const Module ${SYMBOL};
const Module ${SYMBOL}{\"${NAME}\", words_${SYMBOL}};
}  // namespace motorka::shaders
")
file(RENAME "${OUT}.tmp" "${OUT}")
