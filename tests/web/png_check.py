#!/usr/bin/env python3
"""png_check.py -- checks the web view's screenshots (tests/web/browser.pl).

    python3 tests/web/png_check.py OUTDIR/shots.json

For every screenshot: each part's colour (as the renderer draws its top,
RVGCell.colourOf) is found at the place cell.project gives for its top
(the centre, or, when another part stands on it, one of four points
between the centre and the corners), within a few pixels; and between
the first two shots the arm moved: the pixels where its wrist, forearm
and hand were, and where they are, changed (those in the picture).  The PNGs are decoded here (zlib and
struct only): 8-bit RGB or RGBA, not interlaced, as Chromium writes them.
Exit 1 with one line per failed check.
"""
import json
import struct
import sys
import zlib


def decode(path, upto):
    """(width, height, rows of (r,g,b) tuples) of a PNG file: its first
    upto rows (the rows after them are not decoded: they are not looked
    at, and pure Python is slow)."""
    data = open(path, 'rb').read()
    if data[:8] != b'\x89PNG\r\n\x1a\n':
        raise ValueError('%s: not a PNG' % path)
    pos, idat, hdr = 8, b'', None
    while pos < len(data):
        n, kind = struct.unpack('>I4s', data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        pos += 12 + n
        if kind == b'IHDR':
            hdr = struct.unpack('>IIBBBBB', body)
        elif kind == b'IDAT':
            idat += body
        elif kind == b'IEND':
            break
    w, h, depth, ctype, _, _, interlace = hdr
    if depth != 8 or ctype not in (2, 6) or interlace:
        raise ValueError('%s: want 8-bit RGB(A), not interlaced' % path)
    bpp = 3 if ctype == 2 else 4
    raw = zlib.decompress(idat)
    stride = w * bpp
    rows, prev, i = [], bytearray(stride), 0
    for _ in range(min(h, upto)):
        f = raw[i]
        line = bytearray(raw[i + 1:i + 1 + stride])
        i += 1 + stride
        for x in range(stride):
            a = line[x - bpp] if x >= bpp else 0
            b = prev[x]
            c = prev[x - bpp] if x >= bpp else 0
            if f == 1:
                line[x] = (line[x] + a) & 255
            elif f == 2:
                line[x] = (line[x] + b) & 255
            elif f == 3:
                line[x] = (line[x] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                pr = a if pa <= pb and pa <= pc else b if pb <= pc else c
                line[x] = (line[x] + pr) & 255
        rows.append([tuple(line[x:x + 3]) for x in range(0, stride, bpp)])
        prev = line
    return w, h, rows


def near(rows, w, h, pt, rgb, radius=2, tol=24):
    """Is rgb within tol (each channel) at some pixel within radius of pt?"""
    cx, cy = int(round(pt['x'])), int(round(pt['y']))
    for y in range(cy - radius, cy + radius + 1):
        for x in range(cx - radius, cx + radius + 1):
            if 0 <= x < w and 0 <= y < h:
                if all(abs(p - q) <= tol for p, q in zip(rows[y][x], rgb)):
                    return True
    return False


def pixel(rows, pt):
    return rows[int(round(pt['y']))][int(round(pt['x']))]


def main():
    shots = json.load(open(sys.argv[1]))['shots']
    bad, checks = [], 0
    images = []
    for s in shots:
        pts = [p['top'] for p in s['parts']] + [q for p in s['parts'] for q in p['samples']]
        pts += list(s['arm'].values())
        w, h, rows = decode(s['file'], int(max([q['y'] for q in pts] + [0])) + 4)
        h = len(rows)
        images.append((w, h, rows))
        if not s['webgl']:
            bad.append('%s: the page had no WebGL' % s['file'])
            continue
        for p in s['parts']:
            checks += 1
            pts = [p['top']] if not p['covered'] else p['samples']
            if not any(near(rows, w, h, q, p['rgb']) for q in pts):
                bad.append('%s: %s colour %s not at %s (found %s)' % (
                    s['file'], p['name'], p['rgb'], pts[0], pixel(rows, pts[0])))
    (w, h, r0), (_, _, r1) = images[0], images[1]
    a0, a1 = shots[0]['arm'], shots[1]['arm']
    for k in ('wrist', 'forearm', 'hand'):
        for where in (a0[k], a1[k]):
            if not (0 <= where['x'] < w and 0 <= where['y'] < h):
                continue
            checks += 1
            p, q = pixel(r0, where), pixel(r1, where)
            if sum(abs(x - y) for x, y in zip(p, q)) < 40:
                bad.append('the arm did not move: at its %s (%d,%d) both shots have %s' % (
                    k, where['x'], where['y'], p))
    moved = sum(1 for k in ('wrist', 'forearm', 'hand') for where in (a0[k], a1[k])
                if 0 <= where['x'] < w and 0 <= where['y'] < h)
    if moved < 3:
        bad.append('the arm is out of the picture: %d of its points in it' % moved)
    for b in bad:
        print('png_check FAILED: ' + b)
    print('png_check: %d of %d checks passed' % (checks - len(bad), checks))
    sys.exit(1 if bad else 0)


main()
