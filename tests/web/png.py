"""png.py: read a PNG into rows of RGB(A) pixels, with the standard library.

For the web tests: headless Chromium's screenshots are 8-bit RGB or RGBA,
non-interlaced; this decoder takes every colour type at bit depth 8
(greyscale, RGB, palette, grey+alpha, RGBA), undoes the five PNG filters,
and refuses anything else (16-bit, interlaced) with a ValueError naming the
file.  Use:

    import png
    img = png.read("shot.png")        # img.width, img.height (rows decoded lazily)
    r, g, b = img.rgb(x, y)           # a pixel, 0..255
    png.near(img.rgb(x, y), (210, 35, 35), 40)   # within 40 per channel
"""
import struct
import zlib

_SIG = b"\x89PNG\r\n\x1a\n"
_CHANNELS = {0: 1, 2: 3, 3: 1, 4: 2, 6: 4}


class Image:
    """A decoded image: width, height; pixels read with rgb(x, y).

    Rows are unfiltered when first asked for (each needs the one above),
    so reading a few pixels near the top of a large image is cheap."""

    def __init__(self, width, height, channels, palette, raw, name):
        self.width = width
        self.height = height
        self._n = channels
        self._palette = palette
        self._raw = raw
        self._name = name
        self._rows = []

    def _row(self, y):
        n, stride = self._n, self.width * self._n
        while len(self._rows) <= y:
            k = len(self._rows)
            prev = self._rows[-1] if self._rows else bytearray(stride)
            self._rows.append(_unfilter(self._raw, k, stride, n, prev, self._name))
        return self._rows[y]

    def rgb(self, x, y):
        """The (r, g, b) of pixel x, y (rounded to ints, clipped to the image)."""
        x = min(max(int(round(x)), 0), self.width - 1)
        y = min(max(int(round(y)), 0), self.height - 1)
        row, n = self._row(y), self._n
        if self._palette is not None:
            return self._palette[row[x]]
        if n <= 2:
            v = row[x * n]
            return (v, v, v)
        return tuple(row[x * n:x * n + 3])

    @property
    def rows(self):
        """Every row as a list of (r, g, b) tuples (decodes the whole image)."""
        return [[self.rgb(x, y) for x in range(self.width)] for y in range(self.height)]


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
    return Image(w, h, n, palette if ctype == 3 else None, raw, name)


def _unfilter(raw, y, stride, n, prev, name):
    """Row y of the image data with its filter undone."""
    f = raw[y * (stride + 1)]
    line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
    if f == 0:
        return line
    if f == 1:
        for i in range(n, stride):
            line[i] = (line[i] + line[i - n]) & 255
    elif f == 2:
        return bytearray((a + b) & 255 for a, b in zip(line, prev))
    elif f == 3:
        for i in range(stride):
            left = line[i - n] if i >= n else 0
            line[i] = (line[i] + ((left + prev[i]) >> 1)) & 255
    elif f == 4:
        for i in range(stride):
            left = line[i - n] if i >= n else 0
            upleft = prev[i - n] if i >= n else 0
            p = left + prev[i] - upleft
            pa, pb, pc = abs(p - left), abs(p - prev[i]), abs(p - upleft)
            line[i] = (line[i] + (left if pa <= pb and pa <= pc else prev[i] if pb <= pc else upleft)) & 255
    else:
        raise ValueError("%s: row %d has unknown filter %d" % (name, y, f))
    return line


def read(path):
    """Decode the PNG file at path."""
    with open(path, "rb") as f:
        return decode(f.read(), path)


def near(a, b, tol):
    """True when colours a and b differ by at most tol in every channel."""
    return all(abs(int(p) - int(q)) <= tol for p, q in zip(a, b))
