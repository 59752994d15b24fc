// The fuzz build compiles tinyobjloader's implementation here, from Debian's own header, so that
// libFuzzer sees (instruments) the parser it fuzzes; the other builds link Debian's library.
#define TINYOBJLOADER_IMPLEMENTATION
#include <tiny_obj_loader.h>
