// Tiles: bands partition the rows, flags parse and refuse as documented,
// assemble joins and refuses by name, and tile metadata round-trips.
#include <meshtex/image_attributes.h>
#include <meshtex/tiles.h>

#include <gtest/gtest.h>

#include <string>
#include <vector>

using namespace meshtex;

namespace {

tiles::Tile make_tile(const std::string& name, tiles::Region region, int full_width, int full_height, float value) {
    tiles::Tile t;
    t.name = name;
    t.info.program = "meshtex-test";
    t.info.full_width = full_width;
    t.info.full_height = full_height;
    t.info.region = region;
    t.info.digest = "0123456789abcdef";
    t.info.format = "png";
    t.image = Image(region.width, region.height, 1);
    for (float& v : t.image.pixels) v = value;
    return t;
}

std::string error_of(const std::vector<tiles::Tile>& parts) {
    try {
        tiles::assemble(parts);
    } catch (const Error& e) {
        return e.file() + ": " + e.what();
    }
    return "";
}

}  // namespace

TEST(TileBand, BandsCoverEveryRowOnceForAnyCount) {
    for (int height : {1, 2, 7, 64, 1000, 16384})
        for (int count = 1; count <= std::min(height, 40); ++count) {
            int next = 0;
            for (int i = 0; i < count; ++i) {
                const tiles::Region band = tiles::tile_band(i, count, 5, height);
                EXPECT_EQ(band.y, next) << height << " " << count << " " << i;
                EXPECT_GE(band.height, height / count);
                EXPECT_LE(band.height, height / count + 1);
                next = band.y_end();
            }
            EXPECT_EQ(next, height);
        }
}

TEST(TileBand, FollowsTheFloorFormula) {
    // floor(I * H / C): 10 rows in 3 bands are 0-2, 3-5, 6-9.
    EXPECT_EQ(tiles::tile_band(0, 3, 4, 10), (tiles::Region{0, 0, 4, 3}));
    EXPECT_EQ(tiles::tile_band(1, 3, 4, 10), (tiles::Region{0, 3, 4, 3}));
    EXPECT_EQ(tiles::tile_band(2, 3, 4, 10), (tiles::Region{0, 6, 4, 4}));
}

TEST(TileFlags, ParseAndRefuseAsUsageErrors) {
    EXPECT_EQ(tiles::parse_tile("2/3", 8, 10), (tiles::Region{0, 6, 8, 4}));
    EXPECT_EQ(tiles::parse_region("1,2,3,4", 8, 10), (tiles::Region{1, 2, 3, 4}));
    for (const char* bad : {"3/3", "-1/3", "1/0", "1/", "/3", "a/b", "1/3/4", "0/11"}) {
        try {
            tiles::parse_tile(bad, 8, 10);
            ADD_FAILURE() << bad;
        } catch (const Error& e) {
            EXPECT_EQ(e.status(), ExitStatus::Usage) << bad;
        }
    }
    for (const char* bad : {"0,0,0,1", "0,0,9,1", "0,0,8", "-1,0,2,2", "7,9,1,2", "0,0,1,1,1"}) {
        try {
            tiles::parse_region(bad, 8, 10);
            ADD_FAILURE() << bad;
        } catch (const Error& e) {
            EXPECT_EQ(e.status(), ExitStatus::Usage) << bad;
        }
    }
}

TEST(TileAssemble, JoinsBandsAndRectanglesInAnyOrder) {
    std::vector<tiles::Tile> parts{make_tile("b", {2, 0, 2, 3}, 4, 3, 0.5f), make_tile("a", {0, 0, 2, 3}, 4, 3, 0.25f)};
    const Image whole = tiles::assemble(parts);
    ASSERT_EQ(whole.width, 4);
    ASSERT_EQ(whole.height, 3);
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 4; ++x) EXPECT_EQ(whole.at(x, y, 0), x < 2 ? 0.25f : 0.5f);
}

TEST(TileAssemble, NamesTheMissingRectangle) {
    std::vector<tiles::Tile> parts{make_tile("a", {0, 0, 4, 1}, 4, 3, 0), make_tile("c", {0, 2, 4, 1}, 4, 3, 0)};
    EXPECT_NE(error_of(parts).find("x 0-3, rows 1-1"), std::string::npos) << error_of(parts);
    parts = {make_tile("a", {0, 0, 3, 3}, 4, 3, 0)};
    EXPECT_NE(error_of(parts).find("x 3-3, rows 0-2"), std::string::npos) << error_of(parts);
}

TEST(TileAssemble, RefusesOverlapsAndTilesOfAnotherRun) {
    std::vector<tiles::Tile> parts{make_tile("a", {0, 0, 4, 2}, 4, 3, 0), make_tile("b", {0, 1, 4, 2}, 4, 3, 0)};
    EXPECT_EQ(error_of(parts), "b: overlaps a at x 0-3, rows 1-1");
    parts = {make_tile("a", {0, 0, 4, 2}, 4, 3, 0), make_tile("b", {0, 2, 4, 1}, 4, 3, 0)};
    parts[1].info.digest = "fedcba9876543210";
    EXPECT_NE(error_of(parts).find("b: digest fedcba9876543210 differs"), std::string::npos) << error_of(parts);
    parts[1].info.digest = parts[0].info.digest;
    parts[1].info.full_height = 4;
    EXPECT_NE(error_of(parts).find("4x4"), std::string::npos) << error_of(parts);
    parts[1].info.full_height = 3;
    parts[1].image = Image(4, 2, 1);
    EXPECT_NE(error_of(parts).find("b: the image is 4x2"), std::string::npos) << error_of(parts);
}

TEST(TileMetadata, RoundTripsThroughAPng) {
    tiles::TileInfo info;
    info.program = "meshtex-render";
    info.full_width = 6;
    info.full_height = 5;
    info.region = {1, 2, 3, 2};
    info.digest = tiles::digest(std::vector<std::string>{"a", "b"});
    info.format = "png";
    info.type = PixelType::UInt16;
    info.color_space = "sRGB";
    info.png_level = 5;
    info.attributes = {{"meshtex:map", "ao"}};
    ImageWriteOptions whole;
    whole.type = info.type;
    whole.color_space = info.color_space;
    whole.png_level = info.png_level;
    whole.attributes = info.attributes;
    const std::string bytes = write_image(Image(3, 2, 1), "t.png", tiles::tile_write_options(info, whole));
    const tiles::TileInfo back = tiles::parse_tile_info(read_image_attributes(bytes), "t.png");
    EXPECT_EQ(back.program, info.program);
    EXPECT_EQ(back.full_width, 6);
    EXPECT_EQ(back.full_height, 5);
    EXPECT_EQ(back.region, info.region);
    EXPECT_EQ(back.digest, info.digest);
    EXPECT_EQ(back.type, PixelType::UInt16);
    EXPECT_EQ(back.color_space, "sRGB");
    EXPECT_EQ(back.png_level, 5);
    EXPECT_EQ(back.attributes, info.attributes);
}

TEST(TileMetadata, DigestSeparatesParts) {
    EXPECT_NE(tiles::digest(std::vector<std::string>{"ab", "c"}), tiles::digest(std::vector<std::string>{"a", "bc"}));
    EXPECT_EQ(tiles::digest(std::vector<std::string>{"x"}).size(), 16u);
}

TEST(TileFill, ShadedFlagsRoundTripThroughATilesMetadata) {
    // A 5 x 3 region cut from a 7 x 4 image's flags: rows that start shaded,
    // start unshaded, are all one or the other.
    const int w = 7, h = 4;
    std::vector<uint8_t> whole(size_t(w) * h, 0);
    const char* rows[h] = {"0110011", "1111111", "0000000", "1010101"};
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) whole[size_t(y) * w + x] = rows[y][x] == '1';
    tiles::TileInfo info;
    info.program = "meshtex-bake";
    info.full_width = w;
    info.full_height = h;
    info.region = {1, 1, 5, 3};
    info.digest = "0123456789abcdef";
    info.format = "png";
    tiles::set_fill(info, "pull-push", whole);
    EXPECT_EQ(tiles::encode_runs(info.shaded, 5, 3), "0,5;5;1,1,1,1,1");   // "11111", "00000", "01010"
    const std::string bytes = write_image(Image(5, 3, 1), "t.png", tiles::tile_write_options(info, {}));
    const tiles::TileInfo back = tiles::parse_tile_info(read_image_attributes(bytes), "t.png");
    EXPECT_EQ(back.fill, "pull-push");
    EXPECT_EQ(back.shaded, info.shaded);

    // Joined with the tiles around it, the flags are the image's.
    std::vector<tiles::Tile> parts;
    for (const tiles::Region r : {tiles::Region{0, 0, 7, 1}, tiles::Region{0, 1, 1, 3}, tiles::Region{1, 1, 5, 3},
                                  tiles::Region{6, 1, 1, 3}}) {
        tiles::Tile t = make_tile("t", r, w, h, 0);
        tiles::set_fill(t.info, "pull-push", whole);
        parts.push_back(std::move(t));
    }
    EXPECT_EQ(tiles::shaded_flags(parts), whole);
}

TEST(TileFill, RefusesRunsThatDoNotAddUp) {
    for (const char* text : {"0,6;5;5", "5;5", "5;5;5;5", "x;5;5", "2,-1,4;5;5", "5;5;5;"}) {
        try {
            tiles::decode_runs(text, 5, 3, "t.png");
            ADD_FAILURE() << text << " decoded";
        } catch (const Error& e) {
            EXPECT_EQ(e.status(), ExitStatus::InvalidInput) << text;
            EXPECT_EQ(e.file(), "t.png");
        }
    }
}

TEST(TileFill, RoundsAsTheFilesStoreAndReadBack) {
    // The reference is a write and a read of each file type, which share no
    // code with round_to_stored.
    Image image(64, 4, 1);
    for (size_t i = 0; i < image.pixels.size(); ++i)
        image.pixels[i] = float(double(i) * 0.00397 - 0.05 + (i % 7) * 1e-5);   // past both ends of [0, 1]
    image.pixels[3] = 0.5f / 255.0f;   // a tie
    for (const auto& [type, name] :
         {std::pair{PixelType::UInt8, "t.png"}, std::pair{PixelType::UInt16, "t.png"},
          std::pair{PixelType::Half, "t.exr"}, std::pair{PixelType::Float, "t.exr"}}) {
        ImageWriteOptions write;
        write.type = type;
        const Image stored = read_image(write_image(image, name, write), name);
        Image rounded = image;
        tiles::round_to_stored(rounded, type);
        ASSERT_EQ(stored.pixels.size(), rounded.pixels.size());
        for (size_t i = 0; i < rounded.pixels.size(); ++i)
            ASSERT_EQ(rounded.pixels[i], stored.pixels[i]) << "type " << int(type) << " value " << i;
    }
}
