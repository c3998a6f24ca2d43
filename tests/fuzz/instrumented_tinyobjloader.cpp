// tinyobjloader compiled into the OBJ fuzz target, instrumented with it (coverage and
// ASan inside the parser): Debian's libtinyobjloader is prebuilt, and this definition
// takes the place of its symbols in the fuzz binary only.
#define TINYOBJLOADER_IMPLEMENTATION
#include <tiny_obj_loader.h>
