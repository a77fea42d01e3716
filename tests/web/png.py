"""png.py: read a PNG into rows of RGB(A) pixels, with the standard library.

For the web tests: headless Chromium's screenshots are 8-bit RGB or RGBA,
non-interlaced; this decoder takes every colour type at bit depth 8
(greyscale, RGB, palette, grey+alpha, RGBA), undoes the five PNG filters,
and refuses anything else (16-bit, interlaced) with a ValueError naming the
file.  Use:

    import png
    img = png.read("shot.png")        # img.width, img.height
    r, g, b = img.rgb(x, y)           # a pixel, 0..255
    png.near(img.rgb(x, y), (210, 35, 35), 40)   # within 40 per channel
"""
import struct
import zlib

_SIG = b"\x89PNG\r\n\x1a\n"
_CHANNELS = {0: 1, 2: 3, 3: 1, 4: 2, 6: 4}


class Image:
    """A decoded image: width, height, and rows of (r, g, b, a) tuples."""

    def __init__(self, width, height, rows):
        self.width = width
        self.height = height
        self.rows = rows

    def rgb(self, x, y):
        """The (r, g, b) of pixel x, y (rounded to ints, clipped to the image)."""
        x = min(max(int(round(x)), 0), self.width - 1)
        y = min(max(int(round(y)), 0), self.height - 1)
        return self.rows[y][x][:3]


def _paeth(a, b, c):
    p = a + b - c
    pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
    if pa <= pb and pa <= pc:
        return a
    return b if pb <= pc else c


def decode(data, name="<png>"):
    """Decode PNG bytes; ValueError naming `name` for what it cannot read."""
    if data[:8] != _SIG:
        raise ValueError("%s: not a PNG file" % name)
    pos, idat, palette, ihdr = 8, [], None, None
    while pos + 8 <= len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if len(body) != length:
            raise ValueError("%s: chunk %r cut short" % (name, kind))
        pos += 12 + length
        if kind == b"IHDR":
            ihdr = struct.unpack(">IIBBBBB", body)
        elif kind == b"PLTE":
            palette = [tuple(body[i:i + 3]) for i in range(0, len(body), 3)]
        elif kind == b"IDAT":
            idat.append(body)
        elif kind == b"IEND":
            break
    if ihdr is None:
        raise ValueError("%s: no IHDR chunk" % name)
    w, h, depth, ctype, _comp, _filt, interlace = ihdr
    if depth != 8 or ctype not in _CHANNELS or interlace != 0:
        raise ValueError("%s: only 8-bit non-interlaced PNGs are read (depth %d, colour type %d, interlace %d)"
                         % (name, depth, ctype, interlace))
    if ctype == 3 and palette is None:
        raise ValueError("%s: palette image without PLTE" % name)
    n = _CHANNELS[ctype]
    raw = zlib.decompress(b"".join(idat))
    stride = w * n
    if len(raw) != h * (stride + 1):
        raise ValueError("%s: image data is %d bytes, expected %d" % (name, len(raw), h * (stride + 1)))
    rows, prev = [], bytearray(stride)
    for y in range(h):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        if f == 1:
            for i in range(n, stride):
                line[i] = (line[i] + line[i - n]) & 255
        elif f == 2:
            for i in range(stride):
                line[i] = (line[i] + prev[i]) & 255
        elif f == 3:
            for i in range(stride):
                left = line[i - n] if i >= n else 0
                line[i] = (line[i] + ((left + prev[i]) >> 1)) & 255
        elif f == 4:
            for i in range(stride):
                left = line[i - n] if i >= n else 0
                upleft = prev[i - n] if i >= n else 0
                line[i] = (line[i] + _paeth(left, prev[i], upleft)) & 255
        elif f != 0:
            raise ValueError("%s: row %d has unknown filter %d" % (name, y, f))
        prev = line
        if ctype == 2:
            px = [(line[i], line[i + 1], line[i + 2], 255) for i in range(0, stride, 3)]
        elif ctype == 6:
            px = [tuple(line[i:i + 4]) for i in range(0, stride, 4)]
        elif ctype == 0:
            px = [(v, v, v, 255) for v in line]
        elif ctype == 4:
            px = [(line[i], line[i], line[i], line[i + 1]) for i in range(0, stride, 2)]
        else:
            px = [palette[v] + (255,) for v in line]
        rows.append(px)
    return Image(w, h, rows)


def read(path):
    """Decode the PNG file at path."""
    with open(path, "rb") as f:
        return decode(f.read(), path)


def near(a, b, tol):
    """True when colours a and b differ by at most tol in every channel."""
    return all(abs(int(p) - int(q)) <= tol for p, q in zip(a, b))
