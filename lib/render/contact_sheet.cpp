// A contact sheet: one mesh rendered from views spread evenly in azimuth,
// the cells laid out in a near-square grid of one image.
#include <meshtex/render.h>

#include <fmt/format.h>

#include <algorithm>
#include <cassert>
#include <cmath>

namespace meshtex::render {

namespace {

struct Grid {
    int columns, rows;
};

Grid grid_of(int views) {
    const int columns = int(std::ceil(std::sqrt(double(views))));
    return {columns, (views + columns - 1) / columns};
}

// Sheet extent along one axis: cells of `cell` pixels, `gutter` apart.
int64_t extent(int cells, int cell, int gutter) { return int64_t(cells) * cell + int64_t(cells - 1) * gutter; }

}  // namespace

void check_contact_sheet(const RenderOptions& options, const ContactSheetOptions& sheet) {
    auto fail = [](const std::string& message) { throw Error(ExitStatus::Usage, "", message); };
    // Each names the field it begins with (core.h, above Error).
    auto fail_on = [](const std::string& field, const std::string& what) {
        const std::string parameter = "render::ContactSheetOptions::" + field;
        throw Error(ExitStatus::Usage, "", parameter + " " + what).naming({parameter});
    };
    if (sheet.views < 1 || sheet.views > 64)
        fail_on("views", fmt::format("{}: a contact sheet has 1 to 64 views", sheet.views));
    if (sheet.gutter < 0 || sheet.gutter > 256)
        fail_on("gutter", fmt::format("{}: must be 0 to 256 pixels", sheet.gutter));
    check_render_options(options);
    const Grid grid = grid_of(sheet.views);
    const int64_t w = extent(grid.columns, options.width, sheet.gutter), h = extent(grid.rows, options.height, sheet.gutter);
    if (w > 32768 || h > 32768)
        fail(fmt::format("{} views of {}x{}: the sheet of {}x{} exceeds 32768 pixels", sheet.views, options.width,
                         options.height, w, h));
}

RenderResult render_contact_sheet(const Mesh& mesh, const RenderOptions& options, const ContactSheetOptions& sheet,
                                  const std::string& mesh_name) {
    assert(!options.camera);
    const Grid grid = grid_of(sheet.views);
    const int cell_w = options.width, cell_h = options.height;
    RenderResult result;
    result.image = Image(int(extent(grid.columns, cell_w, sheet.gutter)), int(extent(grid.rows, cell_h, sheet.gutter)), 3);
    for (size_t i = 0; i < result.image.pixels.size(); i += 3) {
        result.image.pixels[i] = float(options.background.x);
        result.image.pixels[i + 1] = float(options.background.y);
        result.image.pixels[i + 2] = float(options.background.z);
    }
    const Framing first = resolve_front(mesh, options.framing);   // detected once for every view
    for (int k = 0; k < sheet.views; ++k) {
        RenderOptions view = options;
        view.framing = first;
        view.framing.azimuth = first.azimuth + k * 360.0 / sheet.views;
        if (options.progress) {   // view k is the k-th of `views` equal parts
            constexpr size_t kPart = 1000;
            view.progress = [&options, k, views = size_t(sheet.views)](size_t done, size_t total) {
                options.progress(size_t(k) * kPart + (total ? done * kPart / total : 0), views * kPart);
            };
        }
        const RenderResult cell = render(mesh, view, mesh_name);
        const int x0 = (k % grid.columns) * (cell_w + sheet.gutter), y0 = (k / grid.columns) * (cell_h + sheet.gutter);
        for (int y = 0; y < cell_h; ++y)
            std::copy_n(&cell.image.pixels[size_t(y) * size_t(cell_w) * 3], size_t(cell_w) * 3,
                        &result.image.at(x0, y0 + y, 0));
        if (k == 0) result.camera = cell.camera, result.triangles = cell.triangles;
        result.stats.triangles += cell.stats.triangles;
        result.stats.rejected += cell.stats.rejected;
        result.stats.clipped += cell.stats.clipped;
        result.stats.culled_degenerate += cell.stats.culled_degenerate;
        result.stats.culled_back += cell.stats.culled_back;
        result.stats.fragments += cell.stats.fragments;
    }
    return result;
}

}  // namespace meshtex::render
