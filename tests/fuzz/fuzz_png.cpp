// Fuzz target: PNG through read_image: meshtex's own decoder (8 and 16
// bits, single and banded IDAT), libspng (interlaced) and OpenImageIO
// (palette, tRNS), as the seeds' layouts send them.
#include "image_target.h"

bool meshtex::fuzz::read_input(std::string_view bytes) { return read_image_input(bytes, "fuzz.png"); }

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) { return meshtex::fuzz::run_input(data, size); }
