"""test_web.py: micc --html's replay page and the renderer cell3d.js.

    python3 tests/web/test_web.py MICC

0. png.py decodes an image made here with each of the five PNG filters.
1. Data (no browser): micc --html on the thesis's program (Appendix C as
   MOVES.MIC) embeds the listing line for line as Appendix D, 42 steps
   whose words are Appendix E's, whose listing rows are the lines with
   their address, whose poses are the numbers those lines hold, and whose
   motions start where the last ended and end at the step's pose.  From
   the opcode file (Appendix E as MOVES.OPC) the same steps come back.  A
   program with a step out of reach marks that step with its limit.
2. The replay page in headless Chromium (tests/web/cdp.py): no console
   error, no request leaving the machine; #step=N and ?step=N open at
   step N, the highlighted listing row is step N's line, and it follows
   when the fragment changes; screenshots at two steps differ where the
   arm is (at the wrist's projected place in each) and not at a table
   corner far from it; the next button animates to the next step; a
   rejected step is shown as such.  Without WebGL (--disable-3d-apis) the
   page draws its flat side and top view instead, and still steps.
3. cell3d.js alone on fixture parts (tests/web/cell3d_fixture.js): in the
   top and orbit views the pixel at project() of each part's top centre
   is its colour (an unknown colour grey), a rolled part covers its
   turned footprint and not its unturned one, the side view shows the
   -y face shaded, the held part is drawn at the fingers and not at its
   location, the views face the way docs/web.md says, bad input throws
   a message naming the field.
The last line is "N passed, N failed"; exit 1 on any failure.
"""
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

sys.dont_write_bytecode = True   # no __pycache__ in the tree
HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, HERE)
import cdp  # noqa: E402
import png  # noqa: E402

GOLD = os.path.join(ROOT, "tests", "golden")
THREE = os.environ.get("THREE_DIR", "/usr/share/javascript/three")

passed = 0
failed = 0


def check(what, cond, detail=""):
    global passed, failed
    if cond:
        passed += 1
        print("ok - " + what)
    else:
        failed += 1
        print("not ok - " + what + (": " + str(detail) if detail != "" else ""))
    return cond


def page_data(path):
    with open(path, encoding="utf-8") as f:
        text = f.read()
    m = re.search(r'<script type="application/json" id="rvg-program">(.*?)</script>', text, re.S)
    return json.loads(m.group(1)) if m else None


def near(a, b, tol):
    return all(abs(x - y) <= tol for x, y in zip(a, b))


def run(args, cwd):
    return subprocess.run(args, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                          universal_newlines=True)


# -- 0. the PNG decoder -----------------------------------------------------
def png_bytes(w, h, px, filters):
    """An 8-bit RGB PNG of px[y][x] = (r, g, b), row y filtered with filters[y % len]."""
    import struct
    import zlib

    def paeth(a, b, c):
        p = a + b - c
        pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
        return a if pa <= pb and pa <= pc else b if pb <= pc else c
    raw, prev = bytearray(), bytes(w * 3)
    for y in range(h):
        line = bytes(v for p in px[y] for v in p)
        f = filters[y % len(filters)]
        out = bytearray()
        for i, v in enumerate(line):
            a = line[i - 3] if i >= 3 else 0
            c = prev[i - 3] if i >= 3 else 0
            pred = [0, a, prev[i], (a + prev[i]) >> 1, paeth(a, prev[i], c)][f]
            out.append((v - pred) & 255)
        raw += bytes([f]) + out
        prev = line

    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body))
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(bytes(raw))) + chunk(b"IEND", b""))


def test_png():
    w, h = 7, 10
    px = [[((x * 37 + y * 11) % 256, (x * y * 53) % 256, (255 - x * 29 - y) % 256) for x in range(w)]
          for y in range(h)]
    img = png.decode(png_bytes(w, h, px, [0, 1, 2, 3, 4]), "made")
    got = [[img.rgb(x, y) for x in range(w)] for y in range(h)]
    check("png.py: all five filters decode to the pixels encoded", got == px and (img.width, img.height) == (w, h))
    try:
        png.decode(b"GIF89a", "x.gif")
        check("png.py: not a PNG is refused", False)
    except ValueError as e:
        check("png.py: not a PNG is refused, naming the file", "x.gif" in str(e), e)


# -- 1. the data ---------------------------------------------------------
def test_data(micc, t):
    shutil.copy(os.path.join(GOLD, "appendix_c.mic"), os.path.join(t, "MOVES.MIC"))
    shutil.copy(os.path.join(GOLD, "appendix_e.opc"), os.path.join(t, "MOVES.OPC"))
    r = run([micc, "--html", "replay.html", "MOVES.MIC"], t)
    check("data: micc --html MOVES.MIC exits 0", r.returncode == 0, r.stderr)
    d = page_data(os.path.join(t, "replay.html"))
    if not check("data: the page holds the program's JSON", d is not None):
        return None
    with open(os.path.join(GOLD, "appendix_d.lst")) as f:
        lst = f.read().split("\n")
    if lst and lst[-1] == "":
        lst.pop()
    check("data: the listing is Appendix D line for line", d["listing"] == lst,
          "%d rows vs %d" % (len(d["listing"]), len(lst)))
    with open(os.path.join(GOLD, "appendix_e.opc")) as f:
        opc = [[int(x) for x in line.split(",")] for line in f if line.strip()]
    steps = d["steps"]
    check("data: 42 steps", len(steps) == 42, len(steps))
    check("data: every step within the limits", all(s["ok"] for s in steps) and d["rejected"] == 0)
    check("data: each step's words are Appendix E's",
          all(s["words"] == opc[i][1:] for i, s in enumerate(steps)))
    check("data: steps in address order", [s["addr"] for s in steps] == list(range(42)))
    # each step's rows: the listing lines with its address, its keyword, its numbers
    bad = []
    for s in steps:
        for r_ in s["rows"]:
            f_ = d["listing"][r_].split(" ", 2)
            if int(f_[0]) != s["line"] or int(f_[1]) != s["addr"]:
                bad.append((s["addr"], d["listing"][r_]))
        row = d["listing"][s["rows"][0]]
        kw = row.split(" ", 2)[2].split()[0]
        if kw != s["kind"].upper():
            bad.append((s["addr"], kw, s["kind"]))
        nums = [float(x) for x in re.findall(r"-?\d+\.\d+", row.split(" ", 2)[2])]
        if s["kind"] == "move" and not near(nums, s["pose"], 1e-9):
            bad.append((s["addr"], nums, s["pose"]))
        if s["kind"] == "grip" and abs(nums[0] - s["pose"][5]) > 1e-9:
            bad.append((s["addr"], nums, s["pose"]))
        if s["kind"] == "open" and s["pose"][5] != 3:
            bad.append((s["addr"], "open", s["pose"]))
    check("data: each step's rows are its listing line, address, keyword and pose", not bad, bad[:3])
    # motions: frames_per_step + 1 frames, from where the last ended to the pose
    prev, bad = d["start"], []
    for s in steps:
        fr = s["frames"]
        if len(fr) != d["frames_per_step"] + 1:
            bad.append((s["addr"], "frames", len(fr)))
            continue
        if not near(fr[0]["tip"], prev["tip"], 1e-3) or fr[0]["grip"] != prev["grip"]:
            bad.append((s["addr"], "start", fr[0]["tip"], prev["tip"]))
        if not near(fr[-1]["tip"], s["pose"][:3], 0.01) or abs(fr[-1]["grip"] - s["pose"][5]) > 0.01:
            bad.append((s["addr"], "end", fr[-1]["tip"], s["pose"]))
        g = fr[-1]["grip"]
        f0, f1 = fr[-1]["fingers"]
        if abs(sum((a - b) ** 2 for a, b in zip(f0, f1)) ** 0.5 - g) > 0.01:
            bad.append((s["addr"], "fingers", f0, f1, g))
        prev = fr[-1]
    check("data: each motion runs from the last pose to the step's pose, fingers the grip apart",
          not bad, bad[:3])
    moved = [s for s in steps if s["kind"] == "move" and s["frames"][0]["tip"] != s["frames"][-1]["tip"]]
    mid = moved[1]["frames"][len(moved[1]["frames"]) // 2]["tip"] if len(moved) > 1 else None
    check("data: a motion's middle frame is between its ends",
          mid is not None and mid != moved[1]["frames"][0]["tip"] and mid != moved[1]["frames"][-1]["tip"])
    check("data: home is the start", near(d["start"]["tip"], [5, 0, 0], 0.01))

    # from the opcode file
    r = run([micc, "--html", "opc.html", "MOVES.OPC"], t)
    check("opcodes: micc --html MOVES.OPC exits 0", r.returncode == 0, r.stderr)
    o = page_data(os.path.join(t, "opc.html"))
    if check("opcodes: the page holds the program", o is not None):
        with open(os.path.join(GOLD, "appendix_e.opc")) as f:
            check("opcodes: the listing is the opcode file", o["listing"] == f.read().rstrip("\n").split("\n"))
        check("opcodes: the same 42 steps", len(o["steps"]) == 42, len(o["steps"]))
        check("opcodes: the same words", all(a["words"] == b["words"] for a, b in zip(o["steps"], steps)))
        check("opcodes: the same kinds (move, open, grip)",
              [s["kind"] for s in o["steps"]] == [s["kind"] for s in steps])
        check("opcodes: the same poses within a count",
              all(near(a["pose"][:3] + a["pose"][5:], b["pose"][:3] + b["pose"][5:], 0.02) and
                  near(a["pose"][3:5], b["pose"][3:5], 0.1) for a, b in zip(o["steps"], steps)))
        check("opcodes: each step on its own line", all(s["rows"] == [s["addr"]] for s in o["steps"]))

    # a step out of reach: marked, the program still replayed
    with open(os.path.join(t, "rej.mic"), "w") as f:
        f.write("move (5, 0, 5, -90, 0, 0)\nmove (30, 0, 5, -90, 0, 0)\nopen\n"
                "(* back in reach *)\nmove (8, 3, 1, -90, 0, 3)\ngrip (1)\n")
    r = run([micc, "--html", "rej.html", "rej.mic"], t)
    check("rejected: exit 1", r.returncode == 1, r.returncode)
    j = page_data(os.path.join(t, "rej.html"))
    if check("rejected: the page written", j is not None):
        ok = [s["ok"] for s in j["steps"]]
        check("rejected: steps 1 and 2 rejected, the others not", ok == [True, False, False, True, True], ok)
        check("rejected: the reason is the limit", j["steps"][1]["reason"].startswith("beyond reach"),
              j["steps"][1]["reason"])
        check("rejected: no frames for a rejected step", j["steps"][1]["frames"] == [])
        check("rejected: the next step starts where the arm was",
              near(j["steps"][3]["frames"][0]["tip"], [5, 0, 5], 1e-3))
        check("rejected: the listing carries the range error",
              any(x.startswith("*** RANGE ERROR") for x in j["listing"]))
    return d


# -- 2. the replay page in Chromium ---------------------------------------
def replay_in_browser(b, t, d):
    url = "file://" + os.path.join(t, "replay.html")
    b.open(url + "#step=5")
    b.wait("document.body.dataset.ready === 'yes'")
    check("replay: #step=5 opens at step 5", b.eval("document.body.dataset.step") == "5")
    cur = b.eval("Array.from(document.querySelectorAll('#listing .cur')).map(e => e.textContent)")
    want = [d["listing"][r] for r in d["steps"][5]["rows"]]
    check("replay: the highlighted row is step 5's line", cur == want, (cur, want))
    check("replay: WebGL (the 3-D view, not the flat fallback)", b.eval("!!rvgReplay.cell"))
    b.frame()
    a = b.screenshot()
    wa = b.eval("rvgReplay.cell.project(rvgReplay.program.steps[5].frames[12].wrist)")
    b.eval("location.hash = 'step=9'")
    b.wait("document.body.dataset.step === '9'")
    b.frame()
    c = b.screenshot()
    wc = b.eval("rvgReplay.cell.project(rvgReplay.program.steps[9].frames[12].wrist)")
    cur = b.eval("Array.from(document.querySelectorAll('#listing .cur')).map(e => e.textContent)")
    want = [d["listing"][r] for r in d["steps"][9]["rows"]]
    check("replay: the highlight follows the fragment to step 9", cur == want, (cur, want))
    check("replay: the wrists are apart on the screen",
          abs(wa["x"] - wc["x"]) + abs(wa["y"] - wc["y"]) > 40, (wa, wc))
    diff_a = sum(abs(p - q) for p, q in zip(a.rgb(wa["x"], wa["y"]), c.rgb(wa["x"], wa["y"])))
    diff_c = sum(abs(p - q) for p, q in zip(a.rgb(wc["x"], wc["y"]), c.rgb(wc["x"], wc["y"])))
    check("replay: where the wrist was at step 5, step 9's picture differs", diff_a > 50,
          (a.rgb(wa["x"], wa["y"]), c.rgb(wa["x"], wa["y"])))
    check("replay: where the wrist is at step 9, step 5's picture differs", diff_c > 50,
          (a.rgb(wc["x"], wc["y"]), c.rgb(wc["x"], wc["y"])))
    far = b.eval("rvgReplay.cell.project([18, 12, 0])")
    check("replay: a table corner far from the arm is the same in both",
          a.rgb(far["x"], far["y"]) == c.rgb(far["x"], far["y"]), (a.rgb(far["x"], far["y"]), far))
    check("replay: the arm is drawn (the wrist is not table nor background)",
          not png.near(a.rgb(wa["x"], wa["y"]), (196, 178, 146), 30) and
          not png.near(a.rgb(wa["x"], wa["y"]), (43, 48, 56), 10), a.rgb(wa["x"], wa["y"]))
    # the next button: step 10 opens the gripper (1 in to 3), smoothly
    b.eval("document.getElementById('speed').value = '0.5'")
    b.eval("document.getElementById('next').click()")
    check("replay: next goes to step 10", b.eval("document.body.dataset.step") == "10")
    tips, until = [], time.time() + 15
    while time.time() < until:
        tips.append(b.eval("rvgReplay.cell.arm().links.grip"))
        if tips[-1] == d["steps"][10]["frames"][-1]["grip"]:
            break
        b.pump(0.03)
    z0, z1 = d["steps"][9]["frames"][-1]["grip"], d["steps"][10]["frames"][-1]["grip"]
    between = [z for z in tips if min(z0, z1) + 0.05 < z < max(z0, z1) - 0.05]
    check("replay: the gripper passes through openings between the two steps", len(between) >= 2, tips)
    check("replay: and arrives at step 10's opening", tips[-1] == z1 == 3, (tips[-1], z1))
    b.eval("document.getElementById('speed').value = '4'")
    b.eval("document.getElementById('play').click()")
    b.wait("document.body.dataset.step === '12'", 20)
    check("replay: play steps on by itself", b.eval("rvgReplay.playing()"))
    b.eval("document.getElementById('play').click()")
    check("replay: pause stops it", not b.eval("rvgReplay.playing()"))
    b.open(url + "?step=12")
    b.wait("document.body.dataset.ready === 'yes'")
    check("replay: ?step=12 opens at step 12", b.eval("document.body.dataset.step") == "12")
    check("replay: the slider follows", b.eval("document.getElementById('slider').value") == "12")

    b.open("file://" + os.path.join(t, "rej.html") + "#step=1")
    b.wait("document.body.dataset.ready === 'yes'")
    check("rejected page: step 1 shown as rejected", b.eval("document.body.dataset.rejected") == "yes")
    check("rejected page: its reason on the page",
          "beyond reach" in b.eval("document.getElementById('info').textContent"))
    check("rejected page: its row marked", b.eval("document.querySelector('#listing .cur.rej') !== null"))
    check("rejected page: listed with its line",
          b.eval("document.getElementById('rejlist').textContent").startswith("step 1 (line 2): beyond reach"))
    check("rejected page: the arm stays at step 0's pose",
          b.eval("JSON.stringify(rvgReplay.program.steps[0].frames[12].tip)") == json.dumps([5, 0, 5]).replace(" ", ""))


def replay_without_webgl(t):
    """The replay page where the browser has no WebGL: the flat view, still stepped."""
    with cdp.Browser(width=1000, height=700, args=["--disable-3d-apis"]) as b:
        b.open("file://" + os.path.join(t, "replay.html") + "#step=3")
        b.wait("document.body.dataset.ready === 'yes'")
        check("no WebGL: RVGCell.webgl() says so", b.eval("RVGCell.webgl()") is False)
        check("no WebGL: the flat view instead", b.eval("getComputedStyle(document.getElementById('flat')).display") == "block")
        b.frame()
        a = b.screenshot()
        b.eval("document.getElementById('next').click()")
        b.eval("location.hash = 'step=24'")
        b.wait("document.body.dataset.step === '24'")
        b.frame()
        c = b.screenshot()
        diff = sum(1 for y in range(0, 560, 4) for x in range(0, 590, 4) if a.rgb(x, y) != c.rgb(x, y))
        check("no WebGL: the flat arm moves between steps 3 and 24", diff > 20, diff)
        check("no WebGL: stepped, the highlight follows",
              b.eval("document.querySelector('#listing .cur').textContent").split(" ")[1] == "24")
        errs = b.errors()
        check("no WebGL: no console errors", not errs, errs[:5])
        check("no WebGL: no request left the machine", not b.offsite(), b.offsite())
        # the check itself: a page that does reach out is caught, and the
        # name resolves to nothing
        b.open("about:blank")
        r = b.eval("fetch('http://rvg-offsite.example/x').then(() => 'answered', () => 'failed')")
        check("control: a request off the machine fails (no name resolves)", r == "failed", r)
        check("control: and is caught by the check",
              "http://rvg-offsite.example/x" in b.offsite(), b.offsite())


# -- 3. cell3d.js alone ---------------------------------------------------
def fixture_page(micc, t):
    """The fixture page, self-contained, with links for the pose (3,-10,2,-90,0,1.5) from micc."""
    with open(os.path.join(t, "arm.mic"), "w") as f:
        f.write("move (3, -10, 2, -90, 0, 1.5)\n")
    r = run([micc, "--html", "arm.html", "arm.mic"], t)
    links = page_data(os.path.join(t, "arm.html"))["steps"][0]["frames"][-1] if r.returncode == 0 else None

    def text(p):
        with open(p, encoding="utf-8") as f:
            return f.read()
    page = ("<!DOCTYPE html><html><head><meta charset='utf-8'>"
            "<meta http-equiv='Content-Security-Policy' content=\"default-src 'none'; "
            "script-src 'unsafe-inline'; style-src 'unsafe-inline'\">"
            "<style>body{margin:0} #cell{width:900px;height:650px}</style>"
            "<script>" + text(os.path.join(THREE, "three.min.js")) + "</script>"
            "<script>" + text(os.path.join(THREE, "examples/js/controls/OrbitControls.js")) + "</script>"
            "<script>" + text(os.path.join(ROOT, "prolog/web/cell3d.js")) + "</script>"
            "</head><body><div id='cell'></div><script>window.FIXTURE_LINKS = " + json.dumps(links) +
            ";</script><script>" + text(os.path.join(HERE, "cell3d_fixture.js")) + "</script></body></html>")
    path = os.path.join(t, "fixture.html")
    with open(path, "w", encoding="utf-8") as f:
        f.write(page)
    return path, links


def cell3d_in_browser(b, micc, t):
    path, links = fixture_page(micc, t)
    if not check("cell3d: links for the fixture's arm from micc", links is not None):
        return
    b.open("file://" + path)
    b.wait("document.body.dataset.ready === 'yes'")
    parts = b.eval("fixture.parts")
    held = [p for p in parts if p.get("on") == "gripper"][0]
    for view in ("top", "orbit"):
        b.eval("fixture.view('%s')" % view)
        b.frame()
        img = b.screenshot()
        wrong = []
        for p in parts:
            if p is held:
                continue
            x, y, z = p["location"]
            q = b.eval("fixture.project(%s)" % json.dumps([x, y, z + p["size"][2]]))
            colour = p.get("colour") or p.get("attributes", {}).get("colour")
            want = b.eval("fixture.colour(%s)" % json.dumps(colour))
            got = img.rgb(q["x"], q["y"])
            if not png.near(got, want, 12):
                wrong.append((p["name"], colour, got, want))
        check("cell3d %s: each part's top centre is its colour" % view, not wrong, wrong)
        grey = b.eval("fixture.colour('dark red')")
        check("cell3d %s: an unknown colour is grey" % view, grey == [140, 140, 140], grey)
        # the rolled block: 4 in along y now, not along x
        blue = b.eval("fixture.colour('blue')")
        q_in = b.eval("fixture.project([15, -9.6, 1])")
        q_out = b.eval("fixture.project([16.6, -8, 1])")
        check("cell3d %s: the rolled part covers its turned footprint" % view,
              png.near(img.rgb(q_in["x"], q_in["y"]), blue, 12), img.rgb(q_in["x"], q_in["y"]))
        check("cell3d %s: and not its unturned one" % view,
              not png.near(img.rgb(q_out["x"], q_out["y"]), blue, 60), img.rgb(q_out["x"], q_out["y"]))
        # the held part: at the fingers, not at its location
        tip, f0, f1 = links["tip"], links["fingers"][0], links["fingers"][1]
        ac = [a - c for a, c in zip(f0, f1)]
        n = sum(v * v for v in ac) ** 0.5
        ac = [v / n for v in ac]
        fwd = [ac[1], -ac[0], 0.0]              # across x up, up = +z (hand pointing down)
        if fwd[0] > 0:
            fwd = [-v for v in fwd]             # away from where labels float in the top view
        yellow = b.eval("fixture.colour('yellow')")
        at = [tip[0] + 0.62 * fwd[0], tip[1] + 0.62 * fwd[1], tip[2] + held["size"][2]]
        q = b.eval("fixture.project(%s)" % json.dumps(at))
        check("cell3d %s: the held part is at the fingers" % view,
              png.near(img.rgb(q["x"], q["y"]), yellow, 12), (img.rgb(q["x"], q["y"]), at))
        loc = held["location"]
        q = b.eval("fixture.project(%s)" % json.dumps([loc[0], loc[1], held["size"][2]]))
        check("cell3d %s: and not at its location" % view,
              not png.near(img.rgb(q["x"], q["y"]), yellow, 60), img.rgb(q["x"], q["y"]))
    # the side view: from the robot's right, the -y faces, shaded 0.7
    b.eval("fixture.view('side')")
    b.frame()
    img = b.screenshot()
    q = b.eval("fixture.project([12, 3.5, 0.5])")
    yellow = b.eval("fixture.colour('yellow')")
    check("cell3d side: part4's -y face, yellow shaded 0.7",
          png.near(img.rgb(q["x"], q["y"]), [round(c * 0.7) for c in yellow], 12), img.rgb(q["x"], q["y"]))
    o, px, py, pz = (b.eval("fixture.project(%s)" % json.dumps(p)) for p in
                     ([5, 0, 2], [10, 0, 2], [5, 5, 2], [5, 0, 7]))
    check("cell3d side: x to the right, z up", px["x"] > o["x"] + 50 and pz["y"] < o["y"] - 50,
          (o, px, pz))
    b.eval("fixture.view('top')")
    o, px, py = (b.eval("fixture.project(%s)" % json.dumps(p)) for p in ([5, 0, 0], [10, 0, 0], [5, 5, 0]))
    check("cell3d top: x up the screen, y to the left", px["y"] < o["y"] - 50 and py["x"] < o["x"] - 50,
          (o, px, py))
    b.eval("fixture.view('front')")
    o, py = (b.eval("fixture.project(%s)" % json.dumps(p)) for p in ([5, 0, 2], [5, 5, 2]))
    check("cell3d front: the robot's left on the right", py["x"] > o["x"] + 50, (o, py))
    check("cell3d: setArm(null) says the arm position is unknown", b.eval("fixture.unknown()"))
    msgs = b.eval("fixture.bad()")
    check("cell3d: bad input throws, naming the field",
          "location" in msgs[0] and "size" in msgs[1] and "links" in msgs[2] and "sideways" in msgs[3], msgs)


def main():
    micc = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "micc", "micc"))
    t = tempfile.mkdtemp(prefix="rvg-web.")
    try:
        test_png()
        d = test_data(micc, t)
        with cdp.Browser(width=1000, height=700) as b:
            if d is not None:
                replay_in_browser(b, t, d)
            b.call("Emulation.setDeviceMetricsOverride",
                   {"width": 900, "height": 650, "deviceScaleFactor": 1, "mobile": False})
            cell3d_in_browser(b, micc, t)
            errs = b.errors()
            check("no console errors or uncaught exceptions", not errs, errs[:5])
            off = b.offsite()
            check("no request left the machine", not off, off[:5])
            check("the pages were seen loading", len(b.requests) >= 4, b.requests)
        if d is not None:
            replay_without_webgl(t)
    except cdp.Error as e:
        check("the browser answered", False, e)
    finally:
        shutil.rmtree(t, ignore_errors=True)
    print("%d passed, %d failed" % (passed, failed))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
