// meshtex imageops: image-to-image operations, in the manner of
// OpenImageIO's ImageBufAlgo: each operation is one free function over
// core's Image (row-major, interleaved float channels), defined in
// lib/imageops/<operation>.cpp, so a new filter has an obvious place. Every
// operation is deterministic: the result does not depend on the thread
// count (set_thread_count, core.h). None of them throws; broken
// preconditions are asserts. The module uses core only, so every module
// above it (texture, raster, render, bake, normalmap, check) can use it.
#pragma once

#include <meshtex/core.h>

#include <cstdint>
#include <span>
#include <vector>

namespace meshtex::imageops {

// ===========================================================================
// Colour encoding (srgb_transfer.cpp, encode_srgb.cpp)

// The exact sRGB transfer functions of IEC 61966-2-1 on one value: decoding
// is c / 12.92 up to 0.04045, else ((c + 0.055) / 1.055)^2.4; encoding is
// its inverse (threshold 0.0031308). Values outside [0, 1] are clamped
// first. Computed in double, so 8-bit values round-trip. Cost: one pow.
float srgb_to_linear(float encoded);
float linear_to_srgb(float linear);

// Returns `linear` encoded to sRGB for an 8-bit file: every channel of every
// texel (alpha and data channels included) clamped to [0, 1] and passed
// through linear_to_srgb. Destination: a new image of the source's size and
// channels. Cost: one pow per channel value; threads: parallel over rows.
Image encode_srgb(const Image& linear);

// ===========================================================================
// Resampling (downsample_box.cpp)

// Returns `image` reduced by `factor` in each direction with a box filter:
// each destination texel, every channel, is the mean of its factor x factor
// source texels, summed row by row in a fixed order. The resolve of a
// supersampled frame (render's --aa 4 is factor 2). Preconditions
// (asserted): factor >= 1, the source's width and height divisible by it.
// Cost: O(source texels); threads: parallel over destination rows.
Image downsample_box(const Image& image, int factor);

// ===========================================================================
// Cropping (crop.cpp)

// Returns the width x height pixels of `image` whose top-left is (x, y),
// every channel: one tile of an image computed in parts (tiles.h).
// Preconditions (asserted): the rectangle lies inside the image. Cost: one
// copy of the rectangle; threads: one.
Image crop(const Image& image, int x, int y, int width, int height);

// ===========================================================================
// Hole filling: texels outside a coverage mask, from those inside it.
// `filled` holds one entry per texel (row-major, width * height), nonzero
// where the texel holds a value.

// Gutter padding (Blender's EXTEND margin): fills up to `texels` rings of
// empty texels around the filled ones, in place. Each pass gives every
// empty texel with a filled 8-neighbour the mean of those neighbours, all
// channels, from the previous pass only, so the order of visits does not
// matter; bilinear and mipmapped sampling near an island's edge then read
// island values, not the background. `filled` is updated (the grown texels
// become 1). Stops early when a pass grows nothing. Cost: O(texels x
// passes); threads: all, over bands of rows, with results that do not
// depend on their number.
void dilate(Image& image, std::span<uint8_t> filled, int texels);

// Pull-push hole filling (Gortler et al., "The Lumigraph", 1996): every
// texel whose `filled` entry is 0 gets a value, in place, all channels;
// filled texels keep theirs. A coverage-weighted pyramid is pulled down to
// 1 x 1 (each coarse texel the weight-normalised mean of its 2 x 2
// children), then pushed back up, each empty texel taking the bilinear
// value of the level below it. An empty image, or one with no filled
// texel, is left as it is. Cost: 4/3 of the image in memory and time;
// threads: one.
void pull_push(Image& image, const std::vector<uint8_t>& filled);

// ===========================================================================
// Comparison (difference_image.cpp)

// Returns |a - b| * scale, every channel of every texel, clamped to [0, 1]:
// a picture of where two images differ (meshtex-diff -o). Destination: a new
// image of a's size and channels. Preconditions: a and b have the same size
// and channels (diff::compare_images checks and reports it); where b has
// fewer values the rest of the destination stays 0. Cost: O(texels);
// threads: one.
Image difference_image(const Image& a, const Image& b, double scale);

}  // namespace meshtex::imageops
