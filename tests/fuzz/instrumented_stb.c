/* stb_image compiled into the texture fuzz target, instrumented with it (coverage and
   ASan inside the decoder): Debian's libstb is prebuilt, and this definition takes
   the place of its symbols in the fuzz binary only. */
#define STB_IMAGE_IMPLEMENTATION
#include <stb_image.h>
