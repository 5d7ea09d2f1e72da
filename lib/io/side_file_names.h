// Internal to the io module: names for the files a writer puts beside its
// mesh file (write_mesh_files, io.h), shared by the OBJ and glTF writers.
#pragma once

#include <meshtex/core.h>

#include <map>
#include <string>
#include <string_view>

namespace meshtex::io {

// The file name without its last extension ("cube" for "cube.obj").
std::string file_stem(std::string_view file_name);

// The extension images of this MIME type get ("png", "jpg"), or "bin".
std::string image_file_extension(const ImageSource& image);

// Gives each distinct image a file name beside the mesh file, once: the
// base name of its uri when that is a plain relative name, else
// "<stem>_<hint>.<ext>"; a name already given to other bytes gets a
// numeric suffix. Deterministic for the same sequence of calls.
class ImageFileNames {
public:
    explicit ImageFileNames(std::string stem) : stem_(std::move(stem)) {}
    // The name for `image`, and whether this call named it (so the caller
    // writes its bytes once).
    std::pair<std::string, bool> name(const ImageSource& image, std::string_view hint);

private:
    std::string stem_;
    std::map<std::string, const ImageSource*, std::less<>> by_name_;
};

// `path` %-escaped as a URI reference (RFC 3986): unreserved characters and
// '/' stay, everything else becomes %XX.
std::string escape_uri(std::string_view path);

}  // namespace meshtex::io
