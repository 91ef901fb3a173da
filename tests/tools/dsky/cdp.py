"""Debian's chromium, headless, driven by its DevTools protocol over a WebSocket (websockets'
sync client): start, open a page, evaluate, key and click as a person would, screenshot."""
import base64
import itertools
import json
import os
import re
import shutil
import subprocess
import tempfile
import time
import urllib.request

from websockets.sync.client import connect

# What this machine's chromium needs (/work/.library/env/machines/polyglot.md): no sandbox as
# root, no GPU, and none of its background connections (the network is closed: they are refused
# by the dozen and slow every start).
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--disable-default-apps", "--disable-extensions", "--mute-audio", "--hide-scrollbars",
         "--remote-debugging-address=127.0.0.1", "--remote-debugging-port=0", "--window-size=760,760"]


class BrowserError(RuntimeError):
    pass


def find_chromium():
    exe = os.environ.get("LGCB_CHROMIUM") or shutil.which("chromium") or "/usr/bin/chromium"
    if not os.path.isfile(exe) or not os.access(exe, os.X_OK):
        raise BrowserError(f"no chromium at {exe}: tools/setup.sh installs Debian's package chromium")
    return exe


class Browser:
    def __init__(self, log_path):
        self.profile = tempfile.mkdtemp(prefix="lgcb-chromium-")  # an empty --user-data-dir
        self.log = open(log_path, "w")
        exe = find_chromium()
        self.proc = subprocess.Popen([exe, *FLAGS, f"--user-data-dir={self.profile}", "about:blank"],
                                     stdout=self.log, stderr=subprocess.STDOUT)
        self.port = self._devtools_port(log_path)

    def _devtools_port(self, log_path, timeout_s=30):
        t_end = time.monotonic() + timeout_s
        while time.monotonic() < t_end:
            if self.proc.poll() is not None:
                raise BrowserError(f"chromium exited with {self.proc.returncode} at start: {open(log_path).read()[-2000:]}")
            m = re.search(r"DevTools listening on ws://127\.0\.0\.1:(\d+)/", open(log_path).read())
            if m:
                return int(m.group(1))
            time.sleep(0.1)
        raise BrowserError(f"chromium did not open its DevTools port in {timeout_s} s: {open(log_path).read()[-2000:]}")

    def page(self):
        with urllib.request.urlopen(f"http://127.0.0.1:{self.port}/json/list", timeout=10) as r:
            targets = json.load(r)
        pages = [t for t in targets if t.get("type") == "page"]
        if not pages:
            raise BrowserError("chromium has no page target")
        return Page(pages[0]["webSocketDebuggerUrl"])

    def close(self):
        if self.proc.poll() is None:
            self.proc.terminate()
            try:
                self.proc.wait(10)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()
        self.log.close()
        shutil.rmtree(self.profile, ignore_errors=True)


class Page:
    def __init__(self, ws_url):
        self.ws = connect(ws_url, max_size=64 * 1024 * 1024, open_timeout=10)
        self.ids = itertools.count(1)
        self.console = []  # the page's exceptions and console errors: a test fails on any

    def call(self, method, timeout_s=30, **params):
        i = next(self.ids)
        self.ws.send(json.dumps({"id": i, "method": method, "params": params}))
        t_end = time.monotonic() + timeout_s
        while True:
            left = t_end - time.monotonic()
            if left <= 0:
                raise BrowserError(f"{method}: no answer in {timeout_s} s")
            msg = json.loads(self.ws.recv(timeout=left))
            if msg.get("method") == "Runtime.exceptionThrown":
                self.console.append(msg["params"]["exceptionDetails"].get("exception", {}).get("description", str(msg)))
            elif msg.get("method") == "Runtime.consoleAPICalled" and msg["params"]["type"] == "error":
                self.console.append(" ".join(str(a.get("value", a.get("description"))) for a in msg["params"]["args"]))
            if msg.get("id") == i:
                if "error" in msg:
                    raise BrowserError(f"{method}: {msg['error']}")
                return msg["result"]

    def open(self, url):
        self.call("Runtime.enable")
        self.call("Page.enable")
        self.call("Page.navigate", url=url)
        t_end = time.monotonic() + 15
        while time.monotonic() < t_end:
            r = self.call("Runtime.evaluate", expression="document.readyState === 'complete' && !!window.dsky",
                          returnByValue=True)
            if r["result"].get("value") is True:
                return
            time.sleep(0.1)
        raise BrowserError(f"{url}: the page did not load in 15 s")

    def eval(self, expr):
        r = self.call("Runtime.evaluate", expression=expr, returnByValue=True, awaitPromise=True)
        if "exceptionDetails" in r:
            raise BrowserError(f"evaluate {expr[:60]}: {r['exceptionDetails']}")
        return r["result"].get("value")

    def key(self, key, hold_s=0.0):
        """A key pressed on the keyboard as chromium delivers it to the page (keydown, keyup)."""
        code = {"Enter": 13}.get(key, ord(key.upper()) if len(key) == 1 else 0)
        text = "\r" if key == "Enter" else key
        self.call("Input.dispatchKeyEvent", type="keyDown", key=key, text=text, windowsVirtualKeyCode=code)
        if hold_s:
            time.sleep(hold_s)
        self.call("Input.dispatchKeyEvent", type="keyUp", key=key, windowsVirtualKeyCode=code)

    def click(self, selector, hold_s=0.05):
        """A mouse press and release in the middle of the element."""
        box = self.eval(f"(() => {{ const r = document.querySelector({json.dumps(selector)}).getBoundingClientRect();"
                        f" return [r.x + r.width / 2, r.y + r.height / 2]; }})()")
        x, y = box
        self.call("Input.dispatchMouseEvent", type="mouseMoved", x=x, y=y)
        self.call("Input.dispatchMouseEvent", type="mousePressed", x=x, y=y, button="left", clickCount=1)
        time.sleep(hold_s)
        self.call("Input.dispatchMouseEvent", type="mouseReleased", x=x, y=y, button="left", clickCount=1)

    def screenshot(self, path):
        r = self.call("Page.captureScreenshot", format="png")
        with open(path, "wb") as f:
            f.write(base64.b64decode(r["data"]))

    def close(self):
        self.ws.close()
