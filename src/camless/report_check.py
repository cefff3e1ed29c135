"""``make report-check``: open the Snakemake report in headless Chromium, as a reader would.

Opens ``results/report.html`` in Debian's ``chromium`` and clicks through every view: the
general sections (Workflow, Statistics, About), every category and subcategory, and every
result's view (its eye icon) and information panel.  It fails on

- a missing image (a figure view whose image does not load or has no pixels);
- an empty table view (an HTML view without text, or a table without rows) or a result with no
  view at all: Snakemake offers any file that is not PNG/SVG/JPEG, HTML or PDF as a ``data:``
  link opened in a new tab, which Chromium leaves blank -- the report must show such files as
  HTML (workflow/rules/report.smk renders every CSV as a table page);
- a result without a caption;
- a JavaScript error (an uncaught exception, a ``console.error``, an error in the browser log),
  in the report or in any page it shows.

The browser is driven through the DevTools protocol over ``--remote-debugging-pipe`` (file
descriptors 3 and 4, NUL-separated JSON): no port, no network, no dependency beyond the standard
library and the browser.  Run as ``python -m camless.report_check [results/report.html]``.
"""

from __future__ import annotations

import argparse
import fcntl
import json
import os
import select
import shutil
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

__all__ = ["CHROMIUM_FLAGS", "Chromium", "ReportCheckError", "check_report", "find_chromium",
           "main"]

CHROMIUM_FLAGS = ("--headless", "--no-sandbox", "--disable-gpu",
                  "--disable-background-networking", "--disable-component-update",
                  "--disable-sync", "--no-first-run", "--remote-debugging-pipe")
INSTALL_HINT = ("chromium not found: install Debian's package (`apt-get update && apt-get install "
                "-y chromium`) or point CAMLESS_CHROMIUM at a Chromium/Chrome binary")


class ReportCheckError(RuntimeError):
    """The browser could not be driven (not a finding about the report)."""


def find_chromium() -> str | None:
    """``$CAMLESS_CHROMIUM``, else the first of chromium, chromium-browser, google-chrome."""
    env = os.environ.get("CAMLESS_CHROMIUM")
    if env:
        return env if shutil.which(env) else None
    for name in ("chromium", "chromium-browser", "google-chrome"):
        if shutil.which(name):
            return shutil.which(name)
    return None


class Chromium:
    """Headless Chromium with a DevTools-protocol client on a pipe (a context manager)."""

    def __init__(self, executable: str, timeout_s: float = 30.0):
        self.timeout_s = timeout_s
        self._profile = tempfile.mkdtemp(prefix="camless-chromium-")
        to_browser_r, self._to_browser = os.pipe()
        self._from_browser, from_browser_w = os.pipe()

        def _pipes_at_3_and_4():  # in the child, before exec
            r = fcntl.fcntl(to_browser_r, fcntl.F_DUPFD, 10)
            w = fcntl.fcntl(from_browser_w, fcntl.F_DUPFD, 10)
            os.dup2(r, 3)
            os.dup2(w, 4)

        self._stderr = tempfile.TemporaryFile()
        self.proc = subprocess.Popen(
            [executable, *CHROMIUM_FLAGS, f"--user-data-dir={self._profile}", "about:blank"],
            preexec_fn=_pipes_at_3_and_4, close_fds=False, stdin=subprocess.DEVNULL,
            stdout=subprocess.DEVNULL, stderr=self._stderr)
        os.close(to_browser_r)
        os.close(from_browser_w)
        self._buf = b""
        self._id = 0
        self.events: list[dict] = []

    def __enter__(self) -> Chromium:
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def close(self) -> None:
        for fd in (self._to_browser, self._from_browser):
            try:
                os.close(fd)
            except OSError:
                pass
        if self.proc.poll() is None:
            self.proc.terminate()
            try:
                self.proc.wait(timeout=10)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()
        self._stderr.close()
        shutil.rmtree(self._profile, ignore_errors=True)

    def send(self, method: str, params: dict | None = None, session: str | None = None,
             timeout_s: float | None = None) -> dict:
        """Send one command and return its result (events that arrive meanwhile are kept)."""
        self._id += 1
        msg: dict = {"id": self._id, "method": method, "params": params or {}}
        if session:
            msg["sessionId"] = session
        try:
            os.write(self._to_browser, json.dumps(msg).encode() + b"\0")
        except BrokenPipeError:
            raise ReportCheckError(f"chromium exited: {self._stderr_tail()}") from None
        end = time.monotonic() + (timeout_s or self.timeout_s)
        while True:
            reply = self._receive(end)
            if reply.get("id") == self._id:
                if "error" in reply:
                    raise ReportCheckError(f"{method}: {reply['error']}")
                return reply.get("result", {})
            self.events.append(reply)

    def _receive(self, end: float) -> dict:
        while b"\0" not in self._buf:
            ready, _, _ = select.select([self._from_browser], [], [],
                                        max(end - time.monotonic(), 0))
            if not ready:
                raise ReportCheckError("chromium did not answer in time")
            chunk = os.read(self._from_browser, 1 << 20)
            if not chunk:
                raise ReportCheckError(f"chromium exited: {self._stderr_tail()}")
            self._buf += chunk
        raw, self._buf = self._buf.split(b"\0", 1)
        return json.loads(raw)

    def _stderr_tail(self) -> str:
        self._stderr.seek(0)
        return self._stderr.read().decode(errors="replace")[-2000:]


# JavaScript run in the report page.  Helpers first; every check returns a plain object.
_HELPERS = r"""
window.__rc = {
  sleep: (ms) => new Promise(r => setTimeout(r, ms)),
  async until(pred, ms = 5000) {
    const end = Date.now() + ms;
    while (Date.now() < end) { try { if (pred()) return true; } catch (e) {} await __rc.sleep(50); }
    return false;
  },
  links: () => Array.from(document.querySelectorAll('#app a')),
  link(text) { return __rc.links().find(a => a.textContent.trim() === text); },
  row(label) {
    return Array.from(document.querySelectorAll('#app tr'))
      .find(r => r.cells.length > 1 && r.cells[0].textContent.trim() === label);
  },
};
true
"""


def _js_string(value: str) -> str:
    return json.dumps(value)


class _Page:
    def __init__(self, browser: Chromium, session: str):
        self.browser, self.session = browser, session

    def eval(self, expression: str, context: int | None = None, timeout_s: float = 30.0):
        params: dict = {"expression": expression, "returnByValue": True, "awaitPromise": True}
        if context is not None:
            params["contextId"] = context
        r = self.browser.send("Runtime.evaluate", params, self.session, timeout_s)
        if "exceptionDetails" in r:
            detail = r["exceptionDetails"]
            text = detail.get("exception", {}).get("description") or detail.get("text")
            raise ReportCheckError(f"evaluating a check in the page failed: {text}")
        return r["result"].get("value")

    def child_frame_contexts(self) -> list[tuple[str, int]]:
        """(url, isolated-world context id) of every child frame (the views' iframes)."""
        tree = self.browser.send("Page.getFrameTree", session=self.session)["frameTree"]
        out = []
        stack = list(tree.get("childFrames", []))
        while stack:
            node = stack.pop()
            frame = node["frame"]
            world = self.browser.send("Page.createIsolatedWorld",
                                      {"frameId": frame["id"], "worldName": "report-check"},
                                      self.session)
            out.append((frame.get("url", ""), world["executionContextId"]))
            stack.extend(node.get("childFrames", []))
        return out


def _js_errors(events: list[dict]) -> list[str]:
    errors = []
    for ev in events:
        method, p = ev.get("method"), ev.get("params", {})
        if method == "Runtime.exceptionThrown":
            d = p.get("exceptionDetails", {})
            errors.append("JavaScript exception: "
                          + (d.get("exception", {}).get("description") or d.get("text", "")))
        elif method == "Runtime.consoleAPICalled" and p.get("type") in ("error", "assert"):
            args = " ".join(str(a.get("value", a.get("description", ""))) for a in p["args"])
            errors.append(f"console.{p['type']}: {args}")
        elif method == "Log.entryAdded" and p.get("entry", {}).get("level") == "error":
            e = p["entry"]
            errors.append(f"browser log error ({e.get('source')}): {e.get('text')} "
                          f"{e.get('url', '')}".rstrip())
    return [e[:500] for e in errors]


def check_report(report: str | os.PathLike, chromium: str,
                 say: Callable[[str], None] = print, timeout_s: float = 30.0) -> list[str]:
    """Open every view of ``report`` in ``chromium``; return the problems found (``[]``: none).

    ``say`` receives one line per view opened.
    """
    report = Path(report).resolve()
    problems: list[str] = []
    with Chromium(chromium, timeout_s) as browser:
        target = browser.send("Target.createTarget", {"url": "about:blank"})["targetId"]
        session = browser.send("Target.attachToTarget",
                               {"targetId": target, "flatten": True})["sessionId"]
        for domain in ("Runtime", "Page", "Log"):
            browser.send(f"{domain}.enable", session=session)
        page = _Page(browser, session)
        browser.send("Page.navigate", {"url": report.as_uri()}, session)
        page.eval("new Promise(r => { if (document.readyState === 'complete') r(); "
                  "else addEventListener('load', () => r()); })")
        page.eval(_HELPERS)
        if not page.eval("__rc.until(() => typeof app !== 'undefined' && app.state "
                         "&& __rc.link('Workflow'), 15000)"):
            return [f"{report}: the report app did not start (no 'Workflow' menu entry)"]

        def menu():
            page.eval("app.setView({navbarMode: 'menu'}); __rc.sleep(50)")

        # the general sections
        general = {
            "Workflow": "__rc.until(() => app.state.content === 'rulegraph' && "
                        "document.querySelector('#app svg, #app canvas'))",
            "Statistics": "__rc.until(() => app.state.content === 'stats')",
            "About": "__rc.until(() => app.state.navbarMode === 'reportinfo')",
        }
        for name, ready in general.items():
            menu()
            ok = page.eval(f"(async () => {{ const a = __rc.link({_js_string(name)}); "
                           f"if (!a) return false; a.click(); return await {ready}; }})()")
            say(f"{'ok  ' if ok else 'FAIL'} section {name}")
            if not ok:
                problems.append(f"section {name}: did not open")

        categories = page.eval("categories")
        for category, subcategories in categories.items():
            menu()
            opened = page.eval(f"(async () => {{ const a = __rc.link({_js_string(category)}); "
                               "if (!a) return false; a.click(); "
                               "return await __rc.until(() => app.state.category === "
                               f"{_js_string(category)}); }})()")
            say(f"{'ok  ' if opened else 'FAIL'} category {category}")
            if not opened:
                problems.append(f"category {category}: did not open")
                continue
            for sub, paths in subcategories.items():
                problems += _check_subcategory(page, category, sub, paths, say)
        problems += _js_errors(browser.events)
    return problems


def _check_subcategory(page: _Page, category: str, sub: str, paths: list[str],
                       say: Callable[[str], None]) -> list[str]:
    problems = []
    cat, sc = _js_string(category), _js_string(sub)
    ok = page.eval(f"(async () => {{ app.showCategory({cat}); await __rc.sleep(50); "
                   f"if (app.state.subcategory !== {sc}) {{ const a = __rc.link({sc}); "
                   "if (!a) return false; a.click(); } "
                   f"return await __rc.until(() => app.state.subcategory === {sc} && "
                   "document.querySelector('#app tr')); })()")
    where = f"{category} / {sub}"
    say(f"{'ok  ' if ok else 'FAIL'} subcategory {where}")
    if not ok:
        return [f"subcategory {where}: did not open"]
    for path in paths:
        problems += _check_result(page, where, path, say)
    return problems


def _check_result(page: _Page, where: str, path: str, say: Callable[[str], None]) -> list[str]:
    p = _js_string(path)
    info = page.eval(f"(() => {{ const r = results[{p}]; const row = __rc.row({p}) || "
                     "__rc.row(r.name); if (!row) return null; "
                     "const buttons = row.querySelectorAll('a[type=button]'); "
                     "return {mime: r.mime_type, caption: (r.caption || '').trim().length, "
                     "buttons: buttons.length, "
                     "href: (buttons[0] && buttons[0].getAttribute('href') || '').slice(0, 5)}; "
                     "})()")
    if info is None:
        say(f"FAIL {path}: not listed in {where}")
        return [f"{path}: not listed in {where}"]
    problems = []
    if not info["caption"]:
        problems.append(f"{path}: no caption")
    mime = info["mime"]
    click = (f"(async () => {{ const row = __rc.row({p}) || __rc.row(results[{p}].name); "
             "row.querySelector('a[type=button]').click(); await __rc.sleep(50); ")
    if mime.startswith("image/"):
        loaded = page.eval(
            click + f"if (!await __rc.until(() => app.state.content === 'img' && "
            f"app.state.resultPath === {p})) return 'the view did not open'; "
            "const img = Array.from(document.querySelectorAll('#app img'))"
            f".find(i => i.getAttribute('src') === results[{p}].data_uri); "
            "if (!img) return 'no image element'; "
            "try { await img.decode(); } catch (e) { return 'the image does not load'; } "
            "return img.naturalWidth > 0 && img.naturalHeight > 0 ? '' : 'the image is empty'; "
            "})()")
        if loaded:
            problems.append(f"{path}: missing image ({loaded})")
        kind = "figure"
    elif mime == "text/html" or mime == "application/pdf":
        opened = page.eval(
            click + "return await __rc.until(() => app.state.content === "
            f"{'html' if mime == 'text/html' else 'pdf'!r} && app.state.resultPath === {p} "
            f"&& document.querySelector('#app iframe')); }})()")
        kind = "page"
        if not opened:
            problems.append(f"{path}: the view did not open")
        elif mime == "text/html":
            problems += [f"{path}: {m}" for m in _check_frame(page, path)]
    else:
        kind = "file"
        problems.append(
            f"{path}: empty view ({mime}): the report offers this file only as a data: link "
            "in a new tab, which Chromium leaves blank; show it as HTML (report.smk renders "
            "report CSVs as table pages)")
    page.eval(f"(async () => {{ const row = __rc.row({p}) || __rc.row(results[{p}].name); "
              "const b = row.querySelectorAll('a[type=button]'); "
              "if (b.length > 1) { b[b.length - 1].click(); "
              "await __rc.until(() => app.state.navbarMode === 'resultinfo'); } "
              "app.setView({navbarMode: 'subcategory'}); await __rc.sleep(50); })()")
    say(f"{'ok  ' if not problems else 'FAIL'} {kind} {path}")
    return problems


def _check_frame(page: _Page, path: str) -> list[str]:
    """An HTML view: its frame has text, every table has rows, every image loads."""
    expr = ("(async () => { await new Promise(r => document.readyState === 'complete' ? r() : "
            "addEventListener('load', () => r())); "
            "const imgs = Array.from(document.images); "
            "for (const i of imgs) { try { await i.decode(); } catch (e) {} } "
            "return {text: document.body ? document.body.innerText.trim().length : 0, "
            "tables: Array.from(document.querySelectorAll('table')).map(t => "
            "t.tBodies.length ? Array.from(t.tBodies).reduce((n, b) => n + b.rows.length, 0) "
            ": t.rows.length - 1), "
            "badImages: imgs.filter(i => !(i.naturalWidth > 0)).map(i => "
            "(i.getAttribute('src') || '').slice(0, 60))}; })()")
    frames = []
    for _ in range(50):
        frames = [(u, c) for u, c in page.child_frame_contexts() if u.startswith("data:")]
        if frames:
            break
        time.sleep(0.1)
    if not frames:
        return ["empty view (no page in its frame)"]
    seen = page.eval(expr, context=frames[-1][1])
    problems = []
    if not seen["text"]:
        problems.append("empty view (the page has no text)")
    empty = [i for i, n in enumerate(seen["tables"]) if n <= 0]
    if empty:
        problems.append(f"empty table view (table(s) {empty} without rows)")
    if seen["badImages"]:
        problems.append(f"missing image(s) in the page: {seen['badImages']}")
    return problems


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m camless.report_check",
                                     description=__doc__.splitlines()[0])
    parser.add_argument("report", nargs="?", default="results/report.html")
    parser.add_argument("--timeout", type=float, default=30.0,
                        help="seconds to wait for one browser answer (default 30)")
    args = parser.parse_args(argv)
    chromium = find_chromium()
    if chromium is None:
        print(f"report-check: {INSTALL_HINT}", file=sys.stderr)
        return 2
    if not Path(args.report).is_file():
        print(f"report-check: {args.report} does not exist; build it with `make report` "
              "(after `make reproduce`, or the smoke workflow: `make smoke`)", file=sys.stderr)
        return 2
    print(f"report-check: {args.report} in {chromium}")
    try:
        problems = check_report(args.report, chromium, timeout_s=args.timeout)
    except ReportCheckError as exc:
        print(f"report-check: could not drive the browser: {exc}", file=sys.stderr)
        return 2
    for p in problems:
        print(f"report-check: PROBLEM {p}")
    print(f"report-check: {len(problems)} problem(s)")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
