"""The report page as a browser shows it: headless Chromium (Debian's ``chromium``)
opens ``index.html`` of a fresh run from the file system; every image must load and
nothing may be asked of the network.

Chromium is driven over the DevTools protocol on a pipe (``--remote-debugging-pipe``:
JSON messages ending in NUL on file descriptors 3 and 4), with the standard library only.
Every request is paused (``Fetch``) and recorded, and any that is not a ``file:`` URL is
failed, so a page that tried to reach the network would be caught without anything
leaving the machine; host names resolve to nothing (``--host-resolver-rules``). The
layout is checked from the boxes the browser laid out (not from pixels): the touchdown
cards in one row with the state tables right under them, side by side, and the figures
in rows of equal height, so the page has no empty areas.

Where ``chromium`` is not installed these tests are skipped, saying how to install it
(``apt-get install -y chromium``); in CI (``CI`` set) a missing ``chromium`` fails them,
since ``.ci/run`` installs it.
"""

from __future__ import annotations

import base64
import json
import os
import queue
import shutil
import subprocess
import threading
import time
from pathlib import Path

import pytest
from click.testing import CliRunner

from autoland.cli import main
from autoland.report.files import write_run
from autoland.report.html import write_html
from autoland.scenario import load_scenario
from autoland.scenario.loader import PROJECT_DIR
from autoland.sim.build import simulate
from autoland.sim.result import RunResult

ROOT = PROJECT_DIR
FLARE = ROOT / "tests" / "cases" / "flare_linear.yaml"   # frozen: a flare that passes
TIMEOUT_S = 20.0

FLAGS = [
    "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
    "--disable-background-networking", "--disable-component-update", "--disable-sync",
    "--disable-extensions", "--disable-default-apps", "--no-default-browser-check",
    "--mute-audio", "--disable-dev-shm-usage", "--hide-scrollbars",
    "--host-resolver-rules=MAP * ~NOTFOUND",
]

PAGE_FACTS = """JSON.stringify({
  images: Array.from(document.images).map(i => ({src: i.getAttribute('src'), alt: i.alt,
      complete: i.complete, width: i.naturalWidth, height: i.naturalHeight})),
  resources: performance.getEntriesByType('resource').map(e => e.name),
  scripts: document.scripts.length,
  title: document.title,
  h1: (document.querySelector('h1') || {}).textContent || null,
  cells: Array.from(document.querySelectorAll('td')).map(td => td.textContent),
})"""


MISSING = ("chromium is not installed: the report's browser tests need Debian's chromium "
           "(apt-get update && apt-get install -y chromium; .ci/run does it)")

LAYOUT = """JSON.stringify({
  cards: Array.from(document.querySelectorAll('.cards .card')).map(box),
  tables: Array.from(document.querySelectorAll('.touchdown table')).map(box),
  figures: Array.from(document.querySelectorAll('section.figs .figures figure')).map(box),
  echo: (document.querySelector('section.echo pre') || {}).textContent || '',
  page: box(document.body),
})"""
BOX = ("function box(e) { var r = e.getBoundingClientRect(); return {top: r.top + scrollY, "
       "bottom: r.bottom + scrollY, left: r.left, right: r.right}; }")


def chromium_path() -> str:
    """The Chromium executable; without one the test is skipped (failed in CI), saying
    how to install it."""
    exe = shutil.which("chromium") or ("/usr/bin/chromium" if Path("/usr/bin/chromium").exists()
                                       else None)
    if exe is None:
        if os.environ.get("CI"):
            pytest.fail(MISSING, pytrace=False)
        pytest.skip(MISSING)
    return exe


class Browser:
    """A headless Chromium on a DevTools pipe; ``open`` loads a page and reports on it."""

    def __init__(self, exe: str, profile: Path) -> None:
        to_chrome_r, self._to_chrome = os.pipe()
        self._from_chrome, from_chrome_w = os.pipe()

        def wire_fds() -> None:  # in the child: its fd 3 reads commands, fd 4 writes replies
            os.dup2(to_chrome_r, 3)
            os.dup2(from_chrome_w, 4)

        self.proc = subprocess.Popen(
            [exe, *FLAGS, f"--user-data-dir={profile}", "--remote-debugging-pipe",
             "about:blank"],
            stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
            pass_fds=(3, 4), preexec_fn=wire_fds)
        os.close(to_chrome_r)
        os.close(from_chrome_w)
        self._id = 0
        self._lock = threading.Lock()
        self._replies: dict[int, queue.Queue] = {}
        self.events: queue.Queue = queue.Queue()
        self.requests: list[str] = []
        self.blocked: list[str] = []
        self._session: str | None = None
        threading.Thread(target=self._read, daemon=True).start()

    def _read(self) -> None:
        buf = b""
        while True:
            try:
                chunk = os.read(self._from_chrome, 1 << 16)
            except OSError:
                return
            if not chunk:
                return
            buf += chunk
            while b"\0" in buf:
                raw, buf = buf.split(b"\0", 1)
                msg = json.loads(raw)
                if "id" in msg:
                    self._replies.setdefault(msg["id"], queue.Queue()).put(msg)
                elif msg.get("method") == "Fetch.requestPaused":
                    self._paused(msg)
                else:
                    if msg.get("method") == "Network.requestWillBeSent":
                        self.requests.append(msg["params"]["request"]["url"])
                    self.events.put(msg)

    def _paused(self, msg: dict) -> None:
        params = msg["params"]
        url = params["request"]["url"]
        self.requests.append(url)
        if url.startswith("file:"):
            self._post("Fetch.continueRequest", {"requestId": params["requestId"]},
                       msg.get("sessionId"))
        else:
            self.blocked.append(url)
            self._post("Fetch.failRequest", {"requestId": params["requestId"],
                                             "errorReason": "BlockedByClient"},
                       msg.get("sessionId"))

    def _post(self, method: str, params: dict | None, session: str | None) -> int:
        with self._lock:
            self._id += 1
            msg_id = self._id
            self._replies.setdefault(msg_id, queue.Queue())
            msg = {"id": msg_id, "method": method, "params": params or {}}
            if session:
                msg["sessionId"] = session
            os.write(self._to_chrome, json.dumps(msg).encode() + b"\0")
        return msg_id

    def call(self, method: str, params: dict | None = None, session: str | None = None) -> dict:
        """Send one DevTools command and wait for its result."""
        msg_id = self._post(method, params, session)
        try:
            reply = self._replies[msg_id].get(timeout=TIMEOUT_S)
        except queue.Empty:
            raise AssertionError(f"chromium did not answer {method} in {TIMEOUT_S} s") from None
        if "error" in reply:
            raise AssertionError(f"chromium: {method}: {reply['error']}")
        return reply.get("result", {})

    def open(self, path: Path, screenshot: Path | None = None, width: int = 1200,
             extra: str | None = None) -> dict:
        """Load ``path`` (a file) in a fresh tab; return the page's facts (images, resources,
        scripts, title, first h1, table cells), plus every request and every blocked one,
        and with ``extra`` (a JavaScript expression giving JSON text) its value."""
        self.requests, self.blocked = [], []
        target = self.call("Target.createTarget", {"url": "about:blank"})["targetId"]
        s = self.call("Target.attachToTarget", {"targetId": target, "flatten": True})["sessionId"]
        for method, params in (("Page.enable", None), ("Network.enable", None),
                               ("Fetch.enable", {"patterns": [{"urlPattern": "*"}]}),
                               ("Emulation.setDeviceMetricsOverride",
                                {"width": width, "height": 900, "deviceScaleFactor": 1,
                                 "mobile": False})):
            self.call(method, params, s)
        self.call("Page.navigate", {"url": path.resolve().as_uri()}, s)
        deadline = time.monotonic() + TIMEOUT_S
        while True:
            try:
                ev = self.events.get(timeout=max(0.01, deadline - time.monotonic()))
            except queue.Empty:
                raise AssertionError(f"{path}: no load event in {TIMEOUT_S} s") from None
            if ev.get("method") == "Page.loadEventFired" and ev.get("sessionId") == s:
                break
        facts = json.loads(self.call("Runtime.evaluate", {"expression": PAGE_FACTS,
                                                          "returnByValue": True}, s)
                           ["result"]["value"])
        facts["layout"] = json.loads(self.call("Runtime.evaluate", {
            "expression": f"(function () {{ {BOX} return {LAYOUT}; }})()",
            "returnByValue": True}, s)["result"]["value"])
        if extra is not None:
            facts["extra"] = json.loads(self.call("Runtime.evaluate", {
                "expression": extra, "returnByValue": True}, s)["result"]["value"])
        if screenshot is not None:
            size = self.call("Page.getLayoutMetrics", None, s)["cssContentSize"]
            self.call("Emulation.setDeviceMetricsOverride",
                      {"width": width, "height": int(size["height"]) + 1,
                       "deviceScaleFactor": 1, "mobile": False}, s)
            shot = self.call("Page.captureScreenshot", {"format": "png",
                                                         "captureBeyondViewport": True}, s)
            screenshot.write_bytes(base64.b64decode(shot["data"]))
        self.call("Target.closeTarget", {"targetId": target})
        facts["requests"], facts["blocked"] = list(self.requests), list(self.blocked)
        return facts

    def close(self) -> None:
        try:
            self._post("Browser.close", None, None)
            self.proc.wait(timeout=10)
        except (OSError, subprocess.TimeoutExpired):
            self.proc.kill()
            self.proc.wait()
        finally:
            os.close(self._to_chrome)
            os.close(self._from_chrome)


@pytest.fixture(scope="module")
def browser(tmp_path_factory):
    exe = chromium_path()
    b = Browser(exe, tmp_path_factory.mktemp("chromium-profile"))
    yield b
    b.close()


@pytest.fixture(scope="module")
def fresh_run(tmp_path_factory) -> Path:
    sc = load_scenario(FLARE)
    out = tmp_path_factory.mktemp("run") / "flare"
    write_run(simulate(sc), out)
    return out


@pytest.fixture(scope="module")
def fresh_batch(tmp_path_factory) -> Path:
    """The batch page of 60 members of the linear flare judged by the transport class's
    specs (touchdown quantities with long names, a tail fit and its basis under each)."""
    d = tmp_path_factory.mktemp("batch")
    shutil.copy(FLARE, d / "flare_linear.yaml")
    (d / "mc.yaml").write_text(
        "extends: flare_linear.yaml\nname: flare campaign\nspec_defaults: transport\n"
        "monte_carlo:\n  runs: 60\n  seed: 5\n  dispersions:\n"
        "    initial.h_ft: {normal: {std: 1.5}}\n")
    out = d / "out"
    r = CliRunner().invoke(main, ["batch", str(d / "mc.yaml"), "--out", str(out),
                                  "--workers", "1", "--figures", "none", "-q"])
    assert r.exit_code in (0, 1), r.output
    return out


STATS_WIDTH = """JSON.stringify((function () {
  var wrap = document.querySelector('table.stats').parentElement;
  var t = document.querySelector('table.stats').getBoundingClientRect();
  return {scroll: wrap.scrollWidth, client: wrap.clientWidth, right: t.right,
          main: document.querySelector('main').getBoundingClientRect().right,
          quantity: Array.from(document.querySelectorAll('table.stats tbody td.mono'))
              .map(e => e.innerHTML).filter(h => h.indexOf('touchdown') === 0)[0]};
})())"""


def test_the_batch_statistics_table_fits_the_page(browser, fresh_batch, tmp_path):
    """At the page's own width every column of the statistics table is on the page (no
    scrolling inside it), the quantity names breaking only after their dots."""
    page = browser.open(fresh_batch / "index.html", screenshot=tmp_path / "batch.png",
                        width=1280, extra=STATS_WIDTH)
    w = page["extra"]
    assert w["scroll"] <= w["client"], w
    assert w["right"] <= w["main"], w
    assert ".<wbr>" in w["quantity"], w


def test_chromium_is_installed():
    assert Path(chromium_path()).exists()


def test_every_image_loads_and_nothing_is_requested_from_the_network(browser, fresh_run,
                                                                      tmp_path):
    t0 = time.monotonic()
    shot = tmp_path / "report.png"
    page = browser.open(fresh_run / "index.html", screenshot=shot)
    elapsed = time.monotonic() - t0
    pngs = sorted(p.name for p in fresh_run.glob("*.png"))
    assert len(pngs) == 4
    assert sorted(i["src"] for i in page["images"]) == pngs
    broken = [i for i in page["images"] if not (i["complete"] and i["width"] > 0)]
    assert not broken, f"images that did not load: {broken}"
    assert all(i["alt"] for i in page["images"]), "an image without alt text"
    assert page["blocked"] == [], f"the page asked the network for {page['blocked']}"
    local = fresh_run.resolve().as_uri()
    outside = [u for u in page["requests"] + page["resources"] if not u.startswith(local)]
    assert outside == [], f"requests outside the run folder: {outside}"
    assert len(set(page["requests"])) >= 1 + len(pngs)  # the page and every figure
    assert page["scripts"] == 0
    assert "PASSED" in page["title"] and page["h1"] == "paper flare, linear transport"
    assert shot.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and shot.stat().st_size > 50_000
    assert elapsed < 15.0, f"loading the report took {elapsed:.1f} s"


def test_the_layout_has_no_empty_areas(browser, fresh_run, tmp_path):
    """The touchdown cards in one row, the state tables under them side by side and of
    about one height, the figures two to a row, each row's of one height, one row
    straight under the other; the scenario echo without nulls."""
    shot = tmp_path / "layout.png"
    lay = browser.open(fresh_run / "index.html", screenshot=shot, width=1200)["layout"]
    cards, tables, figs = lay["cards"], lay["tables"], lay["figures"]
    assert len(cards) == 4 and len({round(c["top"]) for c in cards}) == 1
    assert len(tables) == 2 and abs(tables[0]["top"] - tables[1]["top"]) < 1
    assert 0 <= tables[0]["top"] - cards[0]["bottom"] < 30          # right under the cards
    assert abs((tables[0]["bottom"] - tables[0]["top"]) - (tables[1]["bottom"] -
                                                             tables[1]["top"])) < 45
    assert len(figs) == 4
    rows = [figs[i:i + 2] for i in range(0, len(figs), 2)]
    for a, b in rows:
        assert abs(a["top"] - b["top"]) < 1 and abs(a["bottom"] - b["bottom"]) < 2
        assert a["right"] < b["left"]
    for upper, lower in zip(rows, rows[1:], strict=False):
        assert 0 < lower[0]["top"] - upper[0]["bottom"] < 30
    assert lay["echo"] and "null" not in lay["echo"]
    assert shot.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_the_checks_catch_a_broken_image_and_a_network_request(browser, tmp_path):
    """The negative control: a missing file and a remote one (on the loopback address,
    and blocked before any connection) are both reported."""
    page_path = tmp_path / "bad.html"
    page_path.write_text(
        '<!DOCTYPE html><html><head><title>bad</title>'
        '<link rel="stylesheet" href="http://127.0.0.1:9/style.css"></head><body>'
        '<img src="missing.png" alt="missing"><img src="http://127.0.0.1:9/x.png" alt="remote">'
        "</body></html>", encoding="utf-8")
    page = browser.open(page_path)
    assert [i["width"] for i in page["images"]] == [0, 0]
    assert "http://127.0.0.1:9/x.png" in page["blocked"]
    assert "http://127.0.0.1:9/style.css" in page["blocked"]


def test_a_script_in_the_scenario_renders_as_text_in_the_browser(browser, fresh_run, tmp_path):
    run = tmp_path / "evil"
    shutil.copytree(fresh_run, run)
    evil = '<script>document.title="owned"</script><img src=x onerror="document.title=1">'
    summary = json.loads((run / "summary.json").read_text())
    summary["scenario"] = evil
    summary["events"][0]["cause"] = evil
    summary["specs"][0]["name"] = evil
    (run / "summary.json").write_text(json.dumps(summary))
    write_html(RunResult.load(run), run)
    page = browser.open(run / "index.html")
    assert page["scripts"] == 0
    assert page["h1"] == evil
    assert evil in page["title"] and "owned" not in page["title"].replace(evil, "")
    assert evil in page["cells"]
    assert all(i["src"] != "x" for i in page["images"])


def test_without_chromium_the_tests_skip_saying_how_to_install_it(monkeypatch):
    monkeypatch.setattr(shutil, "which", lambda name: None)
    monkeypatch.setattr(Path, "exists", lambda self: False)
    monkeypatch.delenv("CI", raising=False)
    with pytest.raises(pytest.skip.Exception, match="apt-get install -y chromium"):
        chromium_path()
    monkeypatch.setenv("CI", "true")                      # CI installs it: there it fails
    with pytest.raises(pytest.fail.Exception, match="chromium is not installed"):
        chromium_path()
