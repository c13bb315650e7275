#!/usr/bin/env python3
"""Opens a page of weldc view in headless Chromium and checks it as a person would see it.

  browser_check.py PAGE.html[#fragment] SCREENSHOT.png [MESHES]

Waits for the ready flag the page sets (body data-ready="1"), takes a screenshot, and fails
(exit 1, the reason on stderr) if the page logged an error or threw, never got ready, or the
screenshot is blank, or (given MESHES) the robot is not drawn by that many meshes. Chromium is driven over the DevTools protocol on a pipe
(--remote-debugging-pipe), so nothing but Python's standard library is needed.
"""
import base64
import json
import os
import signal
import struct
import subprocess
import sys
import tempfile
import time
import zlib

TIMEOUT_S = 60


class Browser:
    def __init__(self, width, height):
        to_chrome_r, self.to_chrome = os.pipe()
        self.from_chrome, from_chrome_w = os.pipe()
        self.profile = tempfile.TemporaryDirectory(ignore_cleanup_errors=True)
        # Chromium reads commands on fd 3 and writes replies on fd 4: the shell puts the pipes there.
        self.process = subprocess.Popen(
            ["sh", "-c", f'exec chromium "$@" 3<&{to_chrome_r} 4>&{from_chrome_w}', "sh", "--headless", "--no-sandbox", "--remote-debugging-pipe", "--enable-unsafe-swiftshader",
             "--use-angle=swiftshader", "--no-first-run", "--allow-file-access-from-files",
             f"--user-data-dir={self.profile.name}", f"--window-size={width},{height}", "about:blank"],
            pass_fds=(to_chrome_r, from_chrome_w), start_new_session=True,
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.close(to_chrome_r)
        os.close(from_chrome_w)
        self.buffer = b""
        self.next_id = 0
        self.events = []

    def send(self, method, params=None, session=None):
        self.next_id += 1
        message = {"id": self.next_id, "method": method, "params": params or {}}
        if session:
            message["sessionId"] = session
        os.write(self.to_chrome, json.dumps(message).encode() + b"\0")
        while True:
            reply = self.receive()
            if reply.get("id") == self.next_id:
                if "error" in reply:
                    raise RuntimeError(f"{method}: {reply['error']}")
                return reply.get("result", {})
            self.events.append(reply)

    def receive(self):
        while b"\0" not in self.buffer:
            chunk = os.read(self.from_chrome, 1 << 20)
            if not chunk:
                raise RuntimeError("chromium closed the pipe")
            self.buffer += chunk
        message, self.buffer = self.buffer.split(b"\0", 1)
        return json.loads(message)

    def close(self):
        os.killpg(self.process.pid, signal.SIGKILL)  # the browser and its renderer and GPU processes
        self.process.wait()
        self.profile.cleanup()


def problems_in(events):
    """What the page said went wrong: console errors, uncaught exceptions, failed loads."""
    found = []
    for e in events:
        method, params = e.get("method"), e.get("params", {})
        if method == "Runtime.consoleAPICalled" and params.get("type") in ("error", "assert"):
            found.append("console." + params["type"] + ": " + " ".join(str(a.get("value", a.get("description", "")))
                                                                    for a in params.get("args", [])))
        elif method == "Runtime.exceptionThrown":
            details = params.get("exceptionDetails", {})
            found.append("uncaught: " + details.get("exception", {}).get("description", details.get("text", "")))
        elif method == "Log.entryAdded" and params.get("entry", {}).get("level") == "error":
            found.append("log: " + params["entry"].get("text", ""))
    return found


def png_pixels(data):
    """The PNG's width, height, bytes per pixel and unfiltered rows (8-bit RGB or RGBA)."""
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    pos, idat = 8, b""
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour = struct.unpack(">IIBB", body[:10])
            assert depth == 8 and colour in (2, 6), f"PNG depth {depth} colour type {colour}"
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    bpp = 3 if colour == 2 else 4
    raw, stride, rows, previous = zlib.decompress(idat), width * bpp, [], bytearray(width * bpp)
    for y in range(height):
        kind, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            left = line[i - bpp] if i >= bpp else 0
            up, corner = previous[i], previous[i - bpp] if i >= bpp else 0
            if kind == 1:
                line[i] = (line[i] + left) & 255
            elif kind == 2:
                line[i] = (line[i] + up) & 255
            elif kind == 3:
                line[i] = (line[i] + (left + up) // 2) & 255
            elif kind == 4:
                p = left + up - corner
                pa, pb, pc = abs(p - left), abs(p - up), abs(p - corner)
                line[i] = (line[i] + (left if pa <= pb and pa <= pc else up if pb <= pc else corner)) & 255
        rows.append(bytes(line))
        previous = line
    return width, height, bpp, rows


def blank_reason(png):
    """Why the screenshot shows nothing (one colour, or almost), or None."""
    width, height, bpp, rows = png_pixels(png)
    colours = set()
    for y in range(0, height, 4):
        row = rows[y]
        for x in range(0, width, 4):
            colours.add(row[x * bpp:x * bpp + 3])
    if len(colours) < 50:
        return f"the screenshot has {len(colours)} colours: it is blank"
    return None


def main():
    page, screenshot = sys.argv[1], sys.argv[2]
    meshes = sys.argv[3] if len(sys.argv) > 3 else None
    path, _, fragment = page.partition("#")
    url = "file://" + os.path.abspath(path) + ("#" + fragment if fragment else "")
    browser = Browser(1280, 800)
    try:
        target = browser.send("Target.createTarget", {"url": "about:blank"})["targetId"]
        session = browser.send("Target.attachToTarget", {"targetId": target, "flatten": True})["sessionId"]
        for domain in ("Runtime", "Log", "Page"):
            browser.send(domain + ".enable", session=session)
        browser.send("Emulation.setDeviceMetricsOverride",
                     {"width": 1280, "height": 800, "deviceScaleFactor": 1, "mobile": False}, session=session)
        browser.send("Page.navigate", {"url": url}, session=session)
        deadline, ready = time.time() + TIMEOUT_S, False
        while time.time() < deadline and not ready and not problems_in(browser.events):
            answer = browser.send("Runtime.evaluate", {"expression": "document.body && document.body.dataset.ready",
                                                       "returnByValue": True}, session=session)
            ready = answer.get("result", {}).get("value") == "1"
            if not ready:
                time.sleep(0.2)
        problems = problems_in(browser.events)
        if problems:
            sys.exit(f"{page}: the page logged an error: " + "; ".join(problems))
        if not ready:
            sys.exit(f"{page}: the page did not set its ready flag within {TIMEOUT_S} s")
        shot = base64.b64decode(browser.send("Page.captureScreenshot", {"format": "png"}, session=session)["data"])
        with open(screenshot, "wb") as out:
            out.write(shot)
        reason = blank_reason(shot)
        if reason:
            sys.exit(f"{page}: {reason}")
        checked = browser.send("Runtime.evaluate", {"expression": "document.body.dataset.samplesChecked",
                                                    "returnByValue": True}, session=session)["result"].get("value")
        drawn = browser.send("Runtime.evaluate", {"expression": "document.body.dataset.meshesDrawn",
                                                  "returnByValue": True}, session=session)["result"].get("value")
        if meshes is not None and drawn != meshes:
            sys.exit(f"{page}: the robot is drawn by {drawn} meshes, not {meshes}")
        print(f"{page}: ready, no error, {checked} path samples agree with the page's forward kinematics, "
              f"{drawn} meshes drawn; screenshot {screenshot}")
    finally:
        browser.close()


if __name__ == "__main__":
    main()
