// meshtex tiles: one image computed in parts by separate processes (a Slurm
// array, say) and joined byte-identically by meshtex-assemble. A tile is an
// image of just its region, in the format a whole run would write, carrying
// in its metadata the full size, the region, a digest of the inputs and of
// the settings that change pixels, the program and the whole image's final
// write settings. Part of the cli module: regions are chosen by flags, and
// tile metadata and report merging are part of the program contract
// (meshtex(7), meshtex-assemble(1)).
#pragma once

#include <meshtex/cli.h>
#include <meshtex/core.h>
#include <meshtex/image_rows.h>
#include <meshtex/io.h>

#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace CLI {
class App;
class Option;
}

namespace meshtex::tiles {

// A rectangle of pixels: columns [x, x + width), rows [y, y + height), rows
// counted from the top.
struct Region {
    int x = 0, y = 0, width = 0, height = 0;
    size_t area() const { return size_t(width) * size_t(height); }
    int x_end() const { return x + width; }
    int y_end() const { return y + height; }
    bool operator==(const Region&) const = default;
};

// The whole image as a region.
inline Region whole(int width, int height) { return {0, 0, width, height}; }

// Tile `index` of `count` full-width bands of a width x height image: rows
// [floor(index * height / count), floor((index + 1) * height / count)).
// Preconditions (asserted): 0 <= index < count. A band is empty when count
// exceeds height.
Region tile_band(int index, int count, int width, int height);

// --tile INDEX/COUNT and --region X,Y,W,H, parsed against the image's
// size. Throws Error(Usage, "", "--tile 'TEXT': ...") for another form,
// INDEX >= COUNT, COUNT < 1 or an empty band, and Error(Usage, "",
// "--region 'TEXT': ...") for an empty region or one outside the image.
Region parse_tile(std::string_view text, int width, int height);
Region parse_region(std::string_view text, int width, int height);

// The rows of `region` of `rows`, copying nothing: rows asked for are asked
// of `rows` (whole rows, then the region's columns copied out), so a
// producer that computes rows on demand computes only these. `rows` must
// outlive the view.
ImageRows region_rows(const ImageRows& rows, Region region);

// ---------------------------------------------------------------------------
// What a tile records (tile_metadata.cpp).

struct TileInfo {
    std::string program;           // "meshtex-bake"
    int full_width = 0, full_height = 0;
    Region region;
    std::string digest;            // 16 hex digits: inputs and pixel settings
    // The whole image's write settings: format (an image_extension), pixel
    // type, colour-space tag, PNG level, and the attributes a whole run
    // writes (in order), which the tile also carries before its own.
    std::string format;
    PixelType type = PixelType::UInt8;
    std::string color_space;
    int png_level = kDefaultPngLevel;
    std::vector<std::pair<std::string, std::string>> attributes;
    // "pull-push": the texels `shaded` leaves 0 were not computed, and
    // meshtex-assemble fills them over the joined image as the whole run
    // fills its own (meshtex-bake: texels beyond --padding). Empty: none.
    std::string fill;
    std::vector<uint8_t> shaded;   // with fill: region.area() flags, row by row
};

// The record of a tile of `program`'s run: the whole image's size, the
// region, the run's digest, and the format and write options the whole
// image is written with.
TileInfo tile_info(const std::string& program, int full_width, int full_height, Region region, std::string digest,
                   const std::string& format, const ImageWriteOptions& whole);

// The attribute keys of a tile all begin with this.
inline constexpr std::string_view kTileKeyPrefix = "meshtex:tile:";

// The write options of a tile: `whole` (the whole run's) with the tile's
// keys appended to its attributes.
ImageWriteOptions tile_write_options(const TileInfo& info, ImageWriteOptions whole);

// Reads a tile's metadata from its attributes (read_image_attributes, io.h).
// Throws Error(InvalidInput, name, "not a meshtex tile ...") when the keys
// are missing, and names the key when one does not parse.
TileInfo parse_tile_info(const std::vector<std::pair<std::string, std::string>>& attributes,
                         const std::string& name);

// A digest (FNV-1a, 64 bits, as 16 hex digits) of `parts`, each length-
// prefixed so that no two lists collide by concatenation. Not
// cryptographic: it tells tiles of different runs apart, it does not
// authenticate them.
std::string digest(std::span<const std::string> parts);

// ---------------------------------------------------------------------------
// The flags (tile_flags.cpp).

// --tile and --region on a program. After parsing, region(w, h) is the
// region asked for, or nullopt for a whole run.
struct TileFlags {
    std::string tile, region_text;
    CLI::Option* tile_flag = nullptr;
    CLI::Option* region_flag = nullptr;

    void add(CLI::App& app);
    bool active() const;
    std::optional<Region> region(int width, int height) const;
};

// The digest of a tile run: the bytes of every file in `input_paths` and the
// program's settings, CLI11's configuration of `app` (every option with its
// value, defaults included) less the options named in `ignored` (outputs,
// reports, threads, verbosity: what does not change pixels) and the tile
// flags. Throws Error(Usage) for an input read from standard input ("-"),
// whose bytes cannot be read again, and Error(InvalidInput) for an
// unreadable file.
std::string run_digest(const CLI::App& app, std::span<const std::string> input_paths,
                       std::span<const std::string> ignored);

// Writes a tile: `rows` (the region's pixels) with the tile's metadata, as
// program.write_image would write the whole image with `whole`. Throws
// Error(Unsupported, path) for a format other than png and exr, whose
// writers drop the metadata.
void write_tile(cli::Program& program, const std::string& path, const ImageRows& rows, const std::string& format,
                const ImageWriteOptions& whole, const TileInfo& info);

// Adds the region to a tile's report: /tile/{x,y,width,height,full_width,
// full_height,texels,digest}, and /tile/merge/POINTER = RULE for each of
// `rules` (see merge_reports).
void report_tile(cli::JsonObject& report, const TileInfo& info,
                 std::initializer_list<std::pair<std::string_view, std::string_view>> rules);

// ---------------------------------------------------------------------------
// Joining (tile_assemble.cpp).

struct Tile {
    std::string name;   // the file, for errors
    TileInfo info;
    Image image;
};

// The full image from `tiles`. Throws Error(InvalidInput, tile's name, ...)
// for a tile whose image size is not its region's, whose program, digest,
// full size or write settings differ from the first tile's, that overlaps
// another ("overlaps FILE at rows ..."), and Error(InvalidInput, "", ...)
// naming the first missing rectangle when the tiles leave part of the image
// uncovered. Cost: O(pixels) plus O(tiles^2) for the overlap checks.
Image assemble(std::span<const Tile> tiles);

// ---------------------------------------------------------------------------
// Fills over the whole image (tile_fill.cpp).

// The fill a tile of `info`'s run records: `shaded` (the whole image's
// width x height flags) cut to the region, and `fill` named.
void set_fill(TileInfo& info, std::string fill, const std::vector<uint8_t>& shaded);

// The whole image's shaded flags from `tiles` of a fill (their regions
// checked by assemble first), width x height.
std::vector<uint8_t> shaded_flags(std::span<const Tile> tiles);

// Rounds every value of `image` to what a file of pixel type `type` stores
// and reads back (8 and 16 bits: k / (2^bits - 1) after the writers'
// clamp-and-round; half: IEEE binary16, nearest even; float: unchanged), so
// that a fill run before writing sees the values meshtex-assemble reads
// from the tiles. Cost: O(values); threads: all.
void round_to_stored(Image& image, PixelType type);

// The flags of a tile's region as text, and back: per row, the lengths of
// alternating runs, the first of unshaded texels (possibly 0), joined by
// ','; rows joined by ';'. decode throws Error(InvalidInput, name) for text
// that does not parse or does not add up to `width` x `height`.
std::string encode_runs(std::span<const uint8_t> flags, int width, int height);
std::vector<uint8_t> decode_runs(std::string_view text, int width, int height, const std::string& name);

// ---------------------------------------------------------------------------
// Reports (tile_reports.cpp).

// The report of the whole image from the reports of its tiles (JSON texts,
// `names` for errors), into `out` under `prefix` ("/merged"). Stage times
// (/stages/S/wall_seconds, cpu_seconds) are summed; /outputs and /warnings
// concatenated; /threads the largest. Every other number merges by the rule
// its tiles declare in /tile/merge (keyed by JSON pointer): "sum", "max",
// "min", "mean" (weighted by /tile/texels), "rms" (the root of the
// texel-weighted mean of squares); a number without a rule, a string and a
// boolean must be the same in every tile. /tile becomes the full image's.
// Throws Error(InvalidInput, name, ...) for a report that does not parse,
// is not a tile's, or disagrees where it must agree.
void merge_reports(std::span<const std::string> texts, std::span<const std::string> names, cli::JsonObject& out,
                   const std::string& prefix);

}  // namespace meshtex::tiles
