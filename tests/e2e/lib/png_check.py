"""An independent PNG decoder (Python's zlib and struct only) for the tests:
checks the signature, every chunk's CRC, that the IDAT chunks join into one
zlib stream (zlib checks its Adler-32) of exactly the rows IHDR promises,
and undoes the row filters (PNG specification, section 9).

Usage: png_check.py FILE...      prints "W H CHANNELS BITS IDATS SHA1" per file
       (SHA1 of the unfiltered samples), exits 1 on the first bad file."""
import hashlib
import struct
import sys
import zlib

CHANNELS = {0: 1, 4: 2, 2: 3, 6: 4}


def unfilter(data, width, height, bpp):
    stride = width * bpp
    out = bytearray(stride * height)
    prev = bytearray(stride)
    at = 0
    for y in range(height):
        kind, row = data[at], bytearray(data[at + 1:at + 1 + stride])
        at += 1 + stride
        if kind == 1:
            for i in range(bpp, stride):
                row[i] = (row[i] + row[i - bpp]) & 255
        elif kind == 2:
            for i in range(stride):
                row[i] = (row[i] + prev[i]) & 255
        elif kind == 3:
            for i in range(stride):
                left = row[i - bpp] if i >= bpp else 0
                row[i] = (row[i] + ((left + prev[i]) >> 1)) & 255
        elif kind == 4:
            for i in range(stride):
                a = row[i - bpp] if i >= bpp else 0
                b, c = prev[i], prev[i - bpp] if i >= bpp else 0
                pa, pb, pc = abs(b - c), abs(a - c), abs(a + b - 2 * c)
                row[i] = (row[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        elif kind != 0:
            raise ValueError(f"row {y}: filter type {kind}")
        out[y * stride:(y + 1) * stride] = row
        prev = row
    return bytes(out)


def check(path):
    data = open(path, 'rb').read()
    if data[:8] != b'\x89PNG\r\n\x1a\n':
        raise ValueError("no PNG signature")
    at, idat, idats, ihdr, ended = 8, b'', 0, None, False
    while at < len(data):
        size, kind = struct.unpack('>I4s', data[at:at + 8])
        body = data[at + 8:at + 8 + size]
        crc, = struct.unpack('>I', data[at + 8 + size:at + 12 + size])
        if zlib.crc32(kind + body) != crc:
            raise ValueError(f"{kind.decode()} at {at}: bad CRC")
        if kind == b'IHDR':
            ihdr = struct.unpack('>IIBBBBB', body)
        elif kind == b'IDAT':
            idat += body
            idats += 1
        elif kind == b'IEND':
            ended = True
        at += size + 12
    width, height, bits, colour, _, _, interlace = ihdr
    if not ended or interlace or colour not in CHANNELS or bits not in (8, 16):
        raise ValueError(f"not a plain PNG: IHDR {ihdr}, IEND {ended}")
    bpp = CHANNELS[colour] * bits // 8
    rows = zlib.decompress(idat)   # raises on a bad stream or Adler-32
    if len(rows) != height * (1 + width * bpp):
        raise ValueError(f"{len(rows)} bytes of rows, want {height * (1 + width * bpp)}")
    samples = unfilter(rows, width, height, bpp)
    return f"{width} {height} {CHANNELS[colour]} {bits} {idats} {hashlib.sha1(samples).hexdigest()}"


if __name__ == '__main__':
    for name in sys.argv[1:]:
        try:
            print(check(name))
        except Exception as e:
            print(f"{name}: {e}", file=sys.stderr)
            sys.exit(1)
