// Contact sheets: every cell is the single render of its view, pixel for
// pixel, in the documented grid; gutters and empty cells are background.
#include "render_scenes.h"

#include <meshtex/render.h>

#include <gtest/gtest.h>

#include <cstring>

using namespace meshtex;
using namespace render_test;

namespace {

const float* at(const Image& image, int x, int y) {
    return image.pixels.data() + (size_t(y) * size_t(image.width) + size_t(x)) * size_t(image.channels);
}

Mesh box() {
    Mesh m;
    m.positions = {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0, 1, 0}, {0, 0, 1}, {2, 0, 1}, {2, 1, 1}, {0, 1, 1}};
    const uint32_t faces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};
    for (const auto& f : faces) m.add_face({f[0], f[1], f[2], f[3]});
    return m;
}

TEST(RenderContactSheet, EachCellIsTheSingleRenderOfItsView) {
    render::RenderOptions o;
    o.width = 40;
    o.height = 30;
    o.framing.azimuth = 10;
    o.framing.elevation = 25;
    o.wireframe = true;
    const render::ContactSheetOptions sheet{.views = 3, .gutter = 3};
    render::check_contact_sheet(o, sheet);
    const render::RenderResult r = render::render_contact_sheet(box(), o, sheet);
    // 3 views: 2 columns, 2 rows, the last cell empty.
    ASSERT_EQ(r.image.width, 2 * 40 + 3);
    ASSERT_EQ(r.image.height, 2 * 30 + 3);
    size_t fragments = 0;
    for (int k = 0; k < 3; ++k) {
        render::RenderOptions single = o;
        single.framing.azimuth = 10 + k * 120;
        const render::RenderResult cell = render::render(box(), single);
        fragments += cell.stats.fragments;
        const int x0 = (k % 2) * 43, y0 = (k / 2) * 33;
        int mismatched_rows = 0;
        for (int y = 0; y < 30; ++y)
            mismatched_rows += std::memcmp(at(r.image, x0, y0 + y), at(cell.image, 0, y), 40 * 3 * sizeof(float)) != 0;
        EXPECT_EQ(mismatched_rows, 0) << "cell " << k;
    }
    EXPECT_EQ(r.stats.fragments, fragments);
    // The views differ (the box is longer in x), so the comparison above could fail.
    EXPECT_NE(std::memcmp(at(r.image, 0, 15), at(r.image, 43, 15), 40 * 3 * sizeof(float)), 0);
    for (auto [x, y] : std::initializer_list<std::pair<int, int>>{{41, 10}, {10, 31}, {60, 45}, {82, 62}})
        EXPECT_EQ(r.image.at(x, y, 1), float(o.background.y)) << x << "," << y;
}

TEST(RenderContactSheet, OneViewIsTheRender) {
    render::RenderOptions o;
    o.width = o.height = 32;
    const render::RenderResult sheet = render::render_contact_sheet(box(), o, {.views = 1, .gutter = 5});
    const render::RenderResult single = render::render(box(), o);
    ASSERT_EQ(sheet.image.pixels.size(), single.image.pixels.size());
    EXPECT_EQ(std::memcmp(sheet.image.pixels.data(), single.image.pixels.data(), single.image.pixels.size() * 4), 0);
}

TEST(RenderContactSheet, OutOfRangeSheetsAreUsageErrors) {
    render::RenderOptions o;
    auto status = [&](render::ContactSheetOptions s) {
        try {
            render::check_contact_sheet(o, s);
        } catch (const Error& e) {
            return e.status();
        }
        return ExitStatus::Success;
    };
    EXPECT_EQ(status({.views = 0}), ExitStatus::Usage);
    EXPECT_EQ(status({.views = 65}), ExitStatus::Usage);
    EXPECT_EQ(status({.views = 4, .gutter = -1}), ExitStatus::Usage);
    EXPECT_EQ(status({.views = 64, .gutter = 0}), ExitStatus::Success);   // 8 x 512 = 4096
    o.width = 8192;
    EXPECT_EQ(status({.views = 5}), ExitStatus::Success);   // 3 columns of 8192 and 2 gutters
    o.width = 16384;
    EXPECT_EQ(status({.views = 2}), ExitStatus::Usage);     // 2 columns of 16384 and a gutter
    o.width = 0;
    EXPECT_EQ(status({.views = 1}), ExitStatus::Usage);   // the render's own checks
}

}  // namespace
