"""cdp.py: headless Chromium driven over its DevTools pipe, for the web tests.

Standard library only.  Chromium is started with --remote-debugging-pipe
(the protocol on file descriptors 3 and 4, messages ended by NUL), so no
port is opened.  Every host name resolves to nothing
(--host-resolver-rules, loopback excepted) and background networking is
off, and the page's traffic is recorded: a test asserts that every request
stayed on the machine (file:, data:, blob:, about:, or 127.0.0.1 /
localhost) and that the console had no errors.  Use:

    import cdp
    with cdp.Browser(width=1000, height=700) as b:     # args=[more flags]
        b.open("file:///tmp/page.html#step=3")    # waits for the load event
        b.wait("document.body.dataset.ready === 'yes'")
        b.eval("rvgReplay.go(5)")
        img = b.screenshot()                       # a png.Image
        b.errors()        # console errors and uncaught exceptions, as text
        b.offsite()       # requests that would have left the machine
"""
import base64
import fcntl
import json
import os
import select
import shutil
import subprocess
import tempfile
import time

import png

LOCAL_SCHEMES = ("file:", "data:", "blob:", "about:", "chrome-error:", "devtools:")
LOCAL_HOSTS = ("127.0.0.1", "localhost", "[::1]")


def chromium_path():
    """The Chromium binary (CHROMIUM in the environment, else chromium)."""
    return os.environ.get("CHROMIUM") or shutil.which("chromium") or "chromium"


def is_local(url):
    """True when a request for url does not leave the machine."""
    if url.startswith(LOCAL_SCHEMES):
        return True
    for scheme in ("http://", "https://", "ws://", "wss://"):
        if url.startswith(scheme):
            host = url[len(scheme):].split("/", 1)[0]
            host = host.rsplit("@", 1)[-1]
            if host.startswith("["):
                host = host.split("]", 1)[0] + "]"
            else:
                host = host.split(":", 1)[0]
            return host in LOCAL_HOSTS
    return False


class Error(Exception):
    """The browser failed, answered with an error, or timed out."""


class Browser:
    """One headless Chromium with one page, attached over the pipe."""

    def __init__(self, width=1000, height=700, timeout=30.0, args=()):
        self.timeout = timeout
        self.width, self.height = width, height
        self.profile = tempfile.mkdtemp(prefix="rvg-chromium.")
        to_r, self._to_w = os.pipe()       # we write, Chromium reads fd 3
        self._from_r, from_w = os.pipe()   # Chromium writes fd 4, we read

        def child():
            # out of the way first: either pipe end may already be 3 or 4
            hr = fcntl.fcntl(to_r, fcntl.F_DUPFD, 10)
            hw = fcntl.fcntl(from_w, fcntl.F_DUPFD, 10)
            os.dup2(hr, 3)
            os.dup2(hw, 4)
            os.set_inheritable(3, True)
            os.set_inheritable(4, True)

        args = [chromium_path(), "--headless", "--no-sandbox", "--remote-debugging-pipe",
                "--user-data-dir=" + self.profile,
                "--host-resolver-rules=MAP * ~NOTFOUND, EXCLUDE localhost, EXCLUDE 127.0.0.1",
                "--disable-background-networking", "--disable-component-update",
                "--disable-sync", "--disable-default-apps", "--no-first-run",
                "--disable-extensions", "--disable-domain-reliability",
                "--no-default-browser-check", "--mute-audio",
                # WebGL on the CPU (SwiftShader): the pages are our own
                "--enable-unsafe-swiftshader",
                "--window-size=%d,%d" % (width, height)] + list(args) + ["about:blank"]
        self.log = open(os.path.join(self.profile, "stderr"), "wb")
        self.proc = subprocess.Popen(args, stdin=subprocess.DEVNULL, stdout=self.log,
                                     stderr=self.log, preexec_fn=child, close_fds=False)
        os.close(to_r)
        os.close(from_w)
        self._buf = b""
        self._id = 0
        self.events = []
        self.requests = []
        self.console = []
        self.session = None
        try:
            target = self.call("Target.createTarget", {"url": "about:blank"})["targetId"]
            self.session = self.call("Target.attachToTarget",
                                     {"targetId": target, "flatten": True})["sessionId"]
            for domain in ("Page", "Runtime", "Network", "Log"):
                self.call(domain + ".enable")
            self.call("Emulation.setDeviceMetricsOverride",
                      {"width": width, "height": height, "deviceScaleFactor": 1, "mobile": False})
        except Exception:
            self.close()
            raise

    # -- the protocol -------------------------------------------------
    def _send(self, msg):
        data = json.dumps(msg).encode() + b"\0"
        while data:
            n = os.write(self._to_w, data)
            data = data[n:]

    def _read(self, deadline):
        while b"\0" not in self._buf:
            left = deadline - time.time()
            if left <= 0:
                raise Error("Chromium did not answer in %.0f s" % self.timeout)
            r, _, _ = select.select([self._from_r], [], [], left)
            if r:
                chunk = os.read(self._from_r, 1 << 20)
                if not chunk:
                    raise Error("Chromium closed the pipe (exit %s)" % self.proc.poll())
                self._buf += chunk
        msg, self._buf = self._buf.split(b"\0", 1)
        return json.loads(msg)

    def _note(self, m):
        method, p = m.get("method"), m.get("params", {})
        self.events.append(m)
        if method == "Network.requestWillBeSent":
            self.requests.append(p["request"]["url"])
        elif method == "Network.webSocketCreated":
            self.requests.append(p["url"])
        elif method == "Runtime.consoleAPICalled":
            text = " ".join(str(a.get("value", a.get("description", ""))) for a in p.get("args", []))
            self.console.append((p.get("type"), text))
        elif method == "Runtime.exceptionThrown":
            d = p.get("exceptionDetails", {})
            text = d.get("exception", {}).get("description") or d.get("text", "")
            self.console.append(("exception", text))
        elif method == "Log.entryAdded":
            e = p.get("entry", {})
            self.console.append(("log-" + e.get("level", ""), e.get("text", "") + " " + e.get("url", "")))

    def call(self, method, params=None):
        """Send one command (to the page once attached); return its result."""
        self._id += 1
        msg = {"id": self._id, "method": method, "params": params or {}}
        if self.session and not method.startswith("Target."):
            msg["sessionId"] = self.session
        self._send(msg)
        deadline = time.time() + self.timeout
        while True:
            m = self._read(deadline)
            if m.get("id") == self._id:
                if "error" in m:
                    raise Error("%s: %s" % (method, m["error"].get("message")))
                return m.get("result", {})
            self._note(m)

    def pump(self, seconds):
        """Take the events that arrive during the next `seconds`."""
        deadline = time.time() + seconds
        while True:
            try:
                self._note(self._read(deadline))
            except Error:
                if self.proc.poll() is not None:
                    raise
                return

    # -- what the tests use -------------------------------------------
    def open(self, url):
        """Load url and wait for its load event."""
        n = len(self.events)
        self.call("Page.navigate", {"url": url})
        deadline = time.time() + self.timeout
        while not any(e.get("method") == "Page.loadEventFired" for e in self.events[n:]):
            self._note(self._read(deadline))

    def eval(self, expr):
        """The value of a JavaScript expression in the page (awaited)."""
        r = self.call("Runtime.evaluate", {"expression": expr, "returnByValue": True,
                                           "awaitPromise": True})
        if "exceptionDetails" in r:
            d = r["exceptionDetails"]
            raise Error("%s: %s" % (expr, d.get("exception", {}).get("description") or d.get("text")))
        return r.get("result", {}).get("value")

    def wait(self, expr, seconds=None):
        """Wait until expr is true in the page."""
        deadline = time.time() + (seconds or self.timeout)
        while time.time() < deadline:
            if self.eval("!!(%s)" % expr):
                return
            self.pump(0.05)
        raise Error("timed out waiting for %s" % expr)

    def frame(self):
        """Wait for the page to draw a frame (two animation frames)."""
        self.eval("new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)))")

    def screenshot(self):
        """The page's viewport as a png.Image."""
        r = self.call("Page.captureScreenshot", {"format": "png"})
        return png.decode(base64.b64decode(r["data"]), "screenshot")

    def errors(self):
        """Console errors and uncaught exceptions seen so far."""
        return ["%s: %s" % (k, t) for k, t in self.console
                if k in ("error", "assert", "exception", "log-error")]

    def offsite(self):
        """URLs requested that would have left the machine."""
        return [u for u in self.requests if not is_local(u)]

    def close(self):
        try:
            if self.proc.poll() is None:
                try:
                    self.call("Browser.close")
                except Exception:
                    pass
                try:
                    self.proc.wait(5)
                except subprocess.TimeoutExpired:
                    self.proc.kill()
                    self.proc.wait()
        finally:
            for fd in (self._to_w, self._from_r):
                try:
                    os.close(fd)
                except OSError:
                    pass
            self.log.close()
            shutil.rmtree(self.profile, ignore_errors=True)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
