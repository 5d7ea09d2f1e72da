// Fuzz target: the formats read_image leaves to OpenImageIO (EXR, TIFF,
// JPEG seeds). The name has no extension: the content decides, as it does
// for a program reading standard input.
#include "image_target.h"

bool meshtex::fuzz::read_input(std::string_view bytes) { return read_image_input(bytes, "fuzz"); }

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) { return meshtex::fuzz::run_input(data, size); }
