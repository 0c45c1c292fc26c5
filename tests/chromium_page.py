"""Load a page in headless Chromium and report what a reader would see.

Chromium is driven over the DevTools protocol on a pipe
(``--remote-debugging-pipe``: JSON messages ended by NUL on file
descriptors 3 and 4), so no port, no websocket library and no network are
needed. :func:`load_page` returns the console errors, the requests the page
made, the state of every image and a full-page screenshot.
"""

import base64
import contextlib
import fcntl
import json
import os
import select
import shutil
import signal
import subprocess
import tempfile
import time
from dataclasses import dataclass, field

CHROMIUM_NAMES = ("chromium", "chromium-browser", "google-chrome")

_FLAGS = (
    "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
    "--disable-background-networking", "--disable-component-update", "--disable-sync",
    "--disable-dev-shm-usage", "--remote-debugging-pipe",
)

_IMAGES = """JSON.stringify(Array.from(document.images).map(
    img => ({src: img.src.slice(0, 40), complete: img.complete, width: img.naturalWidth})))"""


def find_chromium():
    """The path of a Chromium executable, or None."""
    for name in CHROMIUM_NAMES:
        path = shutil.which(name)
        if path:
            return path
    return None


@dataclass
class Page:
    errors: list = field(default_factory=list)  # console errors, exceptions, failed loads
    requests: list = field(default_factory=list)  # every URL the page asked for
    images: list = field(default_factory=list)  # {"src", "complete", "width"} per <img>
    screenshot: bytes = b""  # PNG of the whole page
    title: str = ""
    element_shots: list = field(default_factory=list)  # PNGs of `element`: after load, then after each action


class _Pipe:
    """The DevTools protocol over Chromium's pipe."""

    def __init__(self, to_browser, from_browser):
        self._out, self._in = to_browser, from_browser
        self._buffer = b""
        self._next_id = 0
        self.events = []

    def send(self, method, params=None, session=None, timeout=30.0):
        """Send a command and return its result, keeping the events that arrive meanwhile."""
        self._next_id += 1
        message = {"id": self._next_id, "method": method, "params": params or {}}
        if session:
            message["sessionId"] = session
        os.write(self._out, json.dumps(message).encode() + b"\0")
        while True:
            reply = self._receive(timeout)
            if reply.get("id") == self._next_id:
                if "error" in reply:
                    raise RuntimeError(f"{method}: {reply['error']}")
                return reply.get("result", {})
            self.events.append(reply)

    def wait_for(self, method, timeout=30.0):
        """Wait for an event named `method`."""
        while not any(event.get("method") == method for event in self.events):
            self.events.append(self._receive(timeout))

    def _receive(self, timeout):
        deadline = time.monotonic() + timeout
        while b"\0" not in self._buffer:
            remaining = deadline - time.monotonic()
            if remaining <= 0 or not select.select([self._in], [], [], remaining)[0]:
                raise TimeoutError("no answer from chromium")
            chunk = os.read(self._in, 1 << 20)
            if not chunk:
                raise EOFError("chromium closed the pipe")
            self._buffer += chunk
        message, self._buffer = self._buffer.split(b"\0", 1)
        return json.loads(message)


WEBGL = ("--use-angle=swiftshader", "--enable-unsafe-swiftshader")
"""Flags for a page that draws with WebGL: Chromium's software renderer."""


def load_page(url, *, chromium=None, width=1200, height=3000, flags=(), settle=0.0, element=None, actions=()):
    """Open `url` in headless Chromium, wait for its load event and inspect it.

    Parameters
    ----------
    url : str
        E.g. ``file:///tmp/report.html``.
    chromium : str, optional
        The executable; :func:`find_chromium` by default.
    width, height : int
        The window, in CSS pixels.
    flags : sequence of str
        More command-line flags (:data:`WEBGL`).
    settle : float
        Seconds to wait after the load event before looking (a page that
        draws what a server sends it later), and after each action.
    element : str, optional
        A CSS selector: screenshots of it, scrolled into view, after the load
        and after each of `actions` (JavaScript run in the page).

    Returns
    -------
    Page
    """
    chromium = chromium or find_chromium()
    to_browser_read, to_browser_write = os.pipe()
    from_browser_read, from_browser_write = os.pipe()
    # The child's ends above 4, so that moving them onto 3 and 4 overwrites neither.
    to_browser_read, from_browser_write = (_above_4(fd) for fd in (to_browser_read, from_browser_write))

    def child_fds():
        # The protocol's fixed descriptors: 3 reads commands, 4 writes replies.
        os.dup2(to_browser_read, 3)
        os.dup2(from_browser_write, 4)

    with tempfile.TemporaryDirectory() as profile:
        # Its own process group, so that its helper processes end with it.
        process = subprocess.Popen(
            [chromium, *_FLAGS, *flags, f"--user-data-dir={profile}", f"--window-size={width},{height}"],
            stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
            pass_fds=(3, 4), preexec_fn=child_fds, start_new_session=True,
        )
        os.close(to_browser_read)
        os.close(from_browser_write)
        pipe = _Pipe(to_browser_write, from_browser_read)
        try:
            return _inspect(pipe, url, width, height, settle, element, actions)
        finally:
            with contextlib.suppress(OSError, EOFError, TimeoutError):
                pipe.send("Browser.close", timeout=5.0)
            with contextlib.suppress(subprocess.TimeoutExpired):
                process.wait(timeout=10.0)
            with contextlib.suppress(ProcessLookupError):
                os.killpg(process.pid, signal.SIGKILL)  # any helper still running
            process.wait()
            os.close(to_browser_write)
            os.close(from_browser_read)


def _above_4(fd):
    """A copy of `fd` numbered 10 or more (the original is closed)."""
    copy = fcntl.fcntl(fd, fcntl.F_DUPFD_CLOEXEC, 10)
    os.close(fd)
    return copy


def _inspect(pipe, url, width, height, settle, element, actions):
    target = pipe.send("Target.createTarget", {"url": "about:blank"})["targetId"]
    session = pipe.send("Target.attachToTarget", {"targetId": target, "flatten": True})["sessionId"]
    for domain in ("Page", "Runtime", "Log", "Network"):
        pipe.send(f"{domain}.enable", session=session)
    pipe.send("Emulation.setDeviceMetricsOverride",
              {"width": width, "height": height, "deviceScaleFactor": 1, "mobile": False}, session=session)
    pipe.events.clear()
    pipe.send("Page.navigate", {"url": url}, session=session)
    pipe.wait_for("Page.loadEventFired")
    time.sleep(settle)

    def evaluate(expression):
        return pipe.send("Runtime.evaluate", {"expression": expression, "returnByValue": True},
                         session=session)["result"]["value"]

    page = Page(title=evaluate("document.title"), images=json.loads(evaluate(_IMAGES)))
    if element is not None:
        locate = (f"(() => {{ const e = document.querySelector({json.dumps(element)}); e.scrollIntoView(); "
                  "const r = e.getBoundingClientRect(); "
                  "return JSON.stringify([r.x + window.scrollX, r.y + window.scrollY, r.width, r.height]); })()")
        for action in (None, *actions):
            if action is not None:
                evaluate(action)
                time.sleep(settle)
            x, y, w, h = json.loads(evaluate(locate))
            time.sleep(0.5)  # a frame drawn at the new scroll position
            shot = pipe.send("Page.captureScreenshot", {"format": "png", "clip": {"x": x, "y": y, "width": w,
                                                                                 "height": h, "scale": 1}},
                             session=session)
            page.element_shots.append(base64.b64decode(shot["data"]))
    shot = pipe.send("Page.captureScreenshot", {"format": "png", "captureBeyondViewport": True},
                     session=session)
    page.screenshot = base64.b64decode(shot["data"])
    for event in pipe.events:
        method, params = event.get("method"), event.get("params", {})
        if method == "Runtime.consoleAPICalled" and params.get("type") in ("error", "assert"):
            page.errors.append(" ".join(str(arg.get("value", arg.get("description")))
                                        for arg in params["args"]))
        elif method == "Runtime.exceptionThrown":
            page.errors.append(params["exceptionDetails"].get("text", "exception"))
        elif method == "Log.entryAdded" and params["entry"]["level"] == "error":
            page.errors.append(params["entry"]["text"])
        elif method == "Network.loadingFailed":
            page.errors.append(f"failed to load: {params.get('errorText')}")
        elif method == "Network.requestWillBeSent":
            page.requests.append(params["request"]["url"])
    return page
