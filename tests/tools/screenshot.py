"""Screenshots of a web page in headless Chromium (Debian's `chromium`), over the Chrome DevTools Protocol.

    shoot(url, out_png, settle) -> (title, png bytes)

Chromium's own `--screenshot` takes the picture as soon as the page has loaded, before a WebAssembly
application (the Rerun web viewer) has drawn anything; here the page runs until `settled(png)` says
the picture is ready (or `timeout_s`). WebGL is drawn by SwiftShader (no GPU on these machines).
The DevTools websocket is tornado's client (a dependency of Dask's distributed, already installed).
"""
from __future__ import annotations

import asyncio
import base64
import json
import socket
import subprocess
import time
import urllib.request


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


async def _shoot(url, settled, timeout_s, size):
    from tornado.websocket import websocket_connect
    port = free_port()
    proc = subprocess.Popen(["chromium", "--headless", "--no-sandbox", "--use-angle=swiftshader",
                             "--enable-unsafe-swiftshader", f"--remote-debugging-port={port}",
                             f"--window-size={size[0]},{size[1]}", "about:blank"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        t_end = time.monotonic() + 30
        while True:
            try:
                targets = json.load(urllib.request.urlopen(f"http://127.0.0.1:{port}/json", timeout=2))
                break
            except OSError:
                if time.monotonic() > t_end:
                    raise
                time.sleep(0.2)
        page = next(t for t in targets if t["type"] == "page")
        ws = await websocket_connect(page["webSocketDebuggerUrl"], max_message_size=200 * 2**20)
        ids = iter(range(1, 10**9))

        async def call(method, **params):
            n = next(ids)
            await ws.write_message(json.dumps({"id": n, "method": method, "params": params}))
            while True:
                msg = json.loads(await ws.read_message())
                if msg.get("id") == n:
                    return msg.get("result", {})
        await call("Page.enable")
        await call("Page.navigate", url=url)
        t_end = time.monotonic() + timeout_s
        while True:
            await asyncio.sleep(2.0)
            png = base64.b64decode((await call("Page.captureScreenshot", format="png"))["data"])
            if settled(png) or time.monotonic() > t_end:
                break
        title = (await call("Runtime.evaluate", expression="document.title"))["result"].get("value", "")
        return title, png
    finally:
        proc.kill()
        proc.wait()


def shoot(url: str, settled=lambda png: False, timeout_s: float = 60.0, size=(1600, 900)):
    return asyncio.run(_shoot(url, settled, timeout_s, size))
