// Internal to the io module: cutting a text file held in memory into pieces
// that threads can parse at the same time (the OBJ reader). Every piece
// starts where a statement starts, so a piece parses as it would inside the
// whole text; the pieces depend only on the text, never on the thread
// count, so neither does anything a reader does piece by piece.
#pragma once

#include <cstddef>
#include <string_view>
#include <vector>

namespace meshtex::io {

// The size a piece aims at. Fixed, not derived from the thread count (see
// above); 64 KiB parses in a fraction of a millisecond, so a mesh of a few
// hundred KB (spot, 330 KB) splits in five and a large one gives every
// core hundreds of pieces.
constexpr size_t kTextChunkBytes = size_t(1) << 16;

// Cuts `text` into consecutive pieces, each of at least `target` bytes but
// the last, by cutting right after the first '\n' that comes `target` bytes
// or more into the piece and ends a line not ending in a backslash (nor a
// backslash and '\r'). A cut thus never splits "\r\n" nor a line continued
// by a backslash (TextSyntax::continuation), whether or not the backslash is
// in a comment. Cost: a search from each cut to the next line end.
std::vector<std::string_view> split_at_line_ends(std::string_view text, size_t target = kTextChunkBytes);

}  // namespace meshtex::io
