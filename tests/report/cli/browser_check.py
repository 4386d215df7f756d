#!/usr/bin/env python3
"""Opens a page in Debian's headless Chromium through the DevTools protocol and writes what
the report tests check: console errors, failed requests, every image's decoding, every
data-key element, and a screenshot of a fixed window.

Usage: browser_check.py PAGE.html SCREENSHOT.png RESULT.json WIDTH HEIGHT [TOP]
(TOP: the screenshot starts that many CSS pixels down the page, for looking at a page by
hand; the tests use 0.)
Exit 0 when the page was examined (the caller judges the result), 77 when an optional tool is
missing (Chromium, python3-websocket; the reason on stderr), 1 on any other failure."""
import base64
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
import urllib.request

SKIP = 77


def main():
    page, screenshot, result_path, width, height = sys.argv[1:6]
    width, height = int(width), int(height)
    top = int(sys.argv[6]) if len(sys.argv) > 6 else 0
    try:
        import websocket  # Debian's python3-websocket
    except ImportError:
        print("skip: python3-websocket is not installed (scripts/setup installs it)", file=sys.stderr)
        return SKIP
    chromium = os.environ.get("GAITSCOPE_CHROMIUM") or shutil.which("chromium")
    if not chromium:
        print("skip: chromium is not installed (scripts/setup installs it)", file=sys.stderr)
        return SKIP
    profile = tempfile.mkdtemp(prefix="gaitscope-browser-")
    process = subprocess.Popen(
        [chromium, "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--hide-scrollbars", "--font-render-hinting=none", "--force-device-scale-factor=1",
         "--remote-debugging-port=0", "--remote-debugging-address=127.0.0.1",
         "--user-data-dir=" + profile, "about:blank"],
        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        return examine(websocket, profile, page, screenshot, result_path, width, height, top)
    finally:
        process.kill()
        process.wait()
        shutil.rmtree(profile, ignore_errors=True)


def examine(websocket, profile, page, screenshot, result_path, width, height, top):
    port_file = os.path.join(profile, "DevToolsActivePort")
    deadline = time.time() + 30
    while not os.path.exists(port_file) or not open(port_file).read().strip():
        if time.time() > deadline:
            raise RuntimeError("chromium did not open its DevTools port")
        time.sleep(0.05)
    port = int(open(port_file).read().split()[0])
    targets = json.load(urllib.request.urlopen("http://127.0.0.1:%d/json/list" % port))
    url = next(t["webSocketDebuggerUrl"] for t in targets if t["type"] == "page")
    ws = websocket.create_connection(url, timeout=30, suppress_origin=True)
    state = {"id": 0, "events": []}

    def call(method, **params):
        state["id"] += 1
        ws.send(json.dumps({"id": state["id"], "method": method, "params": params}))
        while True:
            message = json.loads(ws.recv())
            if message.get("id") == state["id"]:
                if "error" in message:
                    raise RuntimeError("%s: %s" % (method, message["error"]))
                return message.get("result", {})
            state["events"].append(message)

    def wait_for(method):
        deadline = time.time() + 30
        while time.time() < deadline:
            if any(e.get("method") == method for e in state["events"]):
                return
            state["events"].append(json.loads(ws.recv()))
        raise RuntimeError("no " + method)

    for domain in ("Runtime", "Log", "Network", "Page"):
        call(domain + ".enable")
    call("Emulation.setDeviceMetricsOverride", width=width, height=height, deviceScaleFactor=1,
         mobile=False)
    call("Page.navigate", url="file://" + os.path.abspath(page))
    wait_for("Page.loadEventFired")
    images = call("Runtime.evaluate", awaitPromise=True, returnByValue=True, expression="""
        Promise.all([...document.images].map(i => i.decode().then(() => true, () => false)
          .then(ok => ({alt: i.alt, decoded: ok, naturalWidth: i.naturalWidth,
                        naturalHeight: i.naturalHeight}))))""")["result"]["value"]
    keys = call("Runtime.evaluate", returnByValue=True, expression="""
        [...document.querySelectorAll('[data-key]')].map(e => ({key: e.dataset.key,
          value: e.dataset.value, text: e.textContent}))""")["result"]["value"]
    shot = call("Page.captureScreenshot", format="png",
                captureBeyondViewport=True,
                clip={"x": 0, "y": top, "width": width, "height": height, "scale": 1})
    with open(screenshot, "wb") as out:
        out.write(base64.b64decode(shot["data"]))
    problems = []
    requests = []
    for event in state["events"]:
        method, params = event.get("method"), event.get("params", {})
        if method == "Runtime.consoleAPICalled" and params.get("type") in ("error", "assert"):
            problems.append("console: " + json.dumps(params.get("args")))
        elif method == "Runtime.exceptionThrown":
            problems.append("exception: " + json.dumps(params.get("exceptionDetails")))
        elif method == "Log.entryAdded" and params["entry"].get("level") == "error":
            problems.append("log: " + params["entry"].get("text", ""))
        elif method == "Network.loadingFailed":
            problems.append("failed request: " + params.get("errorText", ""))
        elif method == "Network.requestWillBeSent":
            requests.append(params["request"]["url"][:60])
    ws.close()
    with open(result_path, "w") as out:
        json.dump({"problems": problems, "requests": requests, "images": images, "keys": keys},
                  out, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
