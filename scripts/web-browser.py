#!/usr/bin/env python3
"""Loads a page in headless Chromium and prints the text of one element once it exists.

  scripts/web-browser.py URL ELEMENT_ID [--timeout S] [--chromium PATH]
                         [--screenshot OUT.png --size WxH]

Talks to Chromium over the DevTools protocol on a pipe (--remote-debugging-pipe: JSON
messages ending in NUL on file descriptors 3 and 4), so it needs nothing beyond Python's
standard library, and the page runs in real time: performance.now() measures (Chromium's
--virtual-time-budget, the other way to wait for a page, freezes the clock while scripts run).
With --screenshot, the viewport (--size, default 1120x760) is saved as a PNG once the element
exists. Exit code 1, with the page's error text, if the element does not appear in time.
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time


class Pipe:
    def __init__(self, write_fd, read_fd):
        self.w, self.r, self.buf, self.next_id = write_fd, read_fd, b"", 0

    def send(self, method, params=None, session=None):
        self.next_id += 1
        msg = {"id": self.next_id, "method": method, "params": params or {}}
        if session:
            msg["sessionId"] = session
        os.write(self.w, json.dumps(msg).encode() + b"\0")
        while True:
            reply = self.read()
            if reply.get("id") == self.next_id:
                if "error" in reply:
                    raise RuntimeError(f"{method}: {reply['error']}")
                return reply.get("result", {})

    def read(self):
        while b"\0" not in self.buf:
            chunk = os.read(self.r, 1 << 20)
            if not chunk:
                raise RuntimeError("Chromium closed the DevTools pipe")
            self.buf += chunk
        msg, self.buf = self.buf.split(b"\0", 1)
        return json.loads(msg)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("url")
    ap.add_argument("element")
    ap.add_argument("--timeout", type=float, default=120.0)
    ap.add_argument("--chromium", default=shutil.which("chromium") or "chromium")
    ap.add_argument("--screenshot")
    ap.add_argument("--size", default="1120x760")
    args = ap.parse_args()
    to_chrome_r, to_chrome_w = os.pipe()
    from_chrome_r, from_chrome_w = os.pipe()
    profile = tempfile.mkdtemp(prefix="phong-web-chromium-")

    def child_fds():
        # Copies first, so that neither end is overwritten; dup2 onto another
        # number clears close-on-exec.
        r, w = os.dup(to_chrome_r), os.dup(from_chrome_w)
        os.dup2(r, 3)
        os.dup2(w, 4)

    proc = subprocess.Popen(
        [args.chromium, "--headless", "--no-sandbox", "--disable-gpu", "--remote-debugging-pipe",
         f"--user-data-dir={profile}", "--window-size=2000,1000", "about:blank"],
        close_fds=False, preexec_fn=child_fds,
        stdout=subprocess.DEVNULL, stderr=open(os.path.join(profile, "stderr.log"), "w"))
    os.close(to_chrome_r)
    os.close(from_chrome_w)
    pipe = Pipe(to_chrome_w, from_chrome_r)
    try:
        target = pipe.send("Target.createTarget", {"url": args.url})["targetId"]
        session = pipe.send("Target.attachToTarget", {"targetId": target, "flatten": True})["sessionId"]
        width, height = (int(v) for v in args.size.split("x"))
        pipe.send("Emulation.setDeviceMetricsOverride",
                  {"width": width, "height": height, "deviceScaleFactor": 1, "mobile": False}, session)
        expr = (f"(() => {{ const e = document.getElementById({json.dumps(args.element)}); "
                "return e ? e.textContent : null; })()")
        deadline = time.monotonic() + args.timeout
        while time.monotonic() < deadline:
            value = pipe.send("Runtime.evaluate", {"expression": expr, "returnByValue": True},
                              session)["result"].get("value")
            if value is not None:
                if args.screenshot:
                    import base64
                    png = pipe.send("Page.captureScreenshot", {"format": "png"}, session)["data"]
                    with open(args.screenshot, "wb") as fh:
                        fh.write(base64.b64decode(png))
                sys.stdout.write(value + "\n")
                return 0
            time.sleep(0.2)
        err = pipe.send("Runtime.evaluate", {
            "expression": "(document.getElementById('error')||{}).textContent + ' | ' + "
                          "(document.getElementById('status')||{}).textContent",
            "returnByValue": True}, session)["result"].get("value")
        print(f"error: #{args.element} did not appear within {args.timeout} s; page says: {err}",
              file=sys.stderr)
        return 1
    finally:
        try:
            pipe.send("Browser.close")
        except Exception:
            pass
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            proc.kill()
        if os.environ.get("WEB_BROWSER_KEEP"):
            print(open(os.path.join(profile, "stderr.log")).read()[-3000:], file=sys.stderr)
        shutil.rmtree(profile, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
