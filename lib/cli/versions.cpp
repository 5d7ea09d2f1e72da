// The versions of the libraries this build links, for --version. Only the
// libraries' version headers are included here.
#include <meshtex/cli.h>
#include <meshtex/version.h>

#include <CGAL/version.h>
#include <CLI/Version.hpp>
#include <OpenImageIO/oiioversion.h>
#include <OpenMesh/Core/System/config.h>
#include <draco/core/draco_version.h>
#include <fmt/format.h>
#include <opensubdiv/version.h>
#include <tbb/version.h>

namespace meshtex::cli {

std::string version_string(const std::string& program) {
    return fmt::format(
        "{} {} (OpenMesh {}.{}, Draco {}, OpenImageIO {}, OpenSubdiv {}, CGAL {}, oneTBB {}, fmt {}.{}.{}, CLI11 {})",
        program, MESHTEX_VERSION_STRING,
        // OpenMesh 9's OM_GET_MAJ masks the wrong byte (gives 0 for 0x90000).
        OM_VERSION >> 16, (OM_VERSION >> 8) & 0xff, draco::kDracoVersion, OIIO_VERSION_STRING,
        fmt::format("{}.{}.{}", OPENSUBDIV_VERSION_MAJOR, OPENSUBDIV_VERSION_MINOR, OPENSUBDIV_VERSION_PATCH), CGAL_VERSION_STR, TBB_VERSION_STRING,
        FMT_VERSION / 10000, FMT_VERSION / 100 % 100, FMT_VERSION % 100, CLI11_VERSION);
}

}  // namespace meshtex::cli
