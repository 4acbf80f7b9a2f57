"""Servers and page helpers for the browser tests (``tests/browser/test_browser.py``).

- :func:`jupyterlab` and :func:`voila` start a server on 127.0.0.1 on a free
  port, wait until it answers (failing with the server log if the process
  exits first) and always stop it: SIGTERM to its process group (the server
  then shuts its kernels down), SIGKILL after a grace period, and SIGKILL for
  any kernel still alive (kernels run in sessions of their own, so the group
  signal does not reach them).
- :func:`copy_workbook` copies ``notebooks/`` and ``data/`` to a temporary
  folder: the servers run there, so no user file is modified or left with
  outputs.
- :func:`launch_chromium` starts Debian's Chromium headless through Playwright.
- The page helpers find a slider by its description, drag its noUiSlider
  handle with the mouse and time the release-to-redraw latency in the page
  (``performance.now()`` at ``pointerup`` and at the first change of the
  readout and of the figure canvas).

The executables come from the folder of ``sys.executable`` (the venv), not
from PATH.
"""
from contextlib import contextmanager
import io
import json
import os
from pathlib import Path
import re
import secrets
import shutil
import signal
import socket
import subprocess
import sys
import time
import urllib.error
import urllib.request

ROOT = Path(__file__).resolve().parent.parent
#: Where the browser tests write their screenshots and logs; docs/screenshots: the README's copies.
OUT = ROOT / "test-output" / "browser"
DOCS = ROOT / "docs" / "screenshots"


def update_docs_screenshot(shot, name):
    """Copy a screenshot to docs/screenshots for the README, only when asked
    (CRANE_UPDATE_SCREENSHOTS=1): a test run must not change files of the repository."""
    if os.environ.get("CRANE_UPDATE_SCREENSHOTS") == "1":
        DOCS.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(shot, DOCS / name)
BIN = Path(sys.executable).parent
#: Flags seen to keep Chromium quiet and working as root on a closed network.
CHROMIUM_ARGS = ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update",
                 "--disable-sync", "--disable-dev-shm-usage"]
SERVER_START_TIMEOUT_S = 60


# -- servers ------------------------------------------------------------------
def free_port():
    """A TCP port on 127.0.0.1 that was free a moment ago."""
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def copy_workbook(dest):
    """Copy ``notebooks/`` and ``data/`` into ``dest``; returns the notebooks copy."""
    dest = Path(dest)
    ignore = shutil.ignore_patterns(".ipynb_checkpoints", "exports", "__pycache__")
    shutil.copytree(ROOT / "notebooks", dest / "notebooks", ignore=ignore)
    shutil.copytree(ROOT / "data", dest / "data", ignore=ignore)
    return dest / "notebooks"


def server_env(home):
    """Environment for a server: Jupyter's config, data, runtime and lab
    settings in ``home`` (nothing read from or written to the user's ~/.jupyter),
    exports to ``home/exports``, no news toast in JupyterLab."""
    home = Path(home)
    env = dict(os.environ)
    for name, sub in [("JUPYTER_CONFIG_DIR", "config"), ("JUPYTER_RUNTIME_DIR", "runtime"),
                      ("JUPYTERLAB_SETTINGS_DIR", "lab-settings"),
                      ("JUPYTERLAB_WORKSPACES_DIR", "lab-workspaces"), ("IPYTHONDIR", "ipython")]:
        (home / sub).mkdir(parents=True, exist_ok=True)
        env[name] = str(home / sub)
    env["CRANE_EXPORT_DIR"] = str(home / "exports")
    env["PATH"] = f"{BIN}{os.pathsep}{env.get('PATH', '')}"
    env.pop("MPLBACKEND", None)  # the notebooks choose their backend (%matplotlib widget)
    news = home / "lab-settings" / "@jupyterlab" / "apputils-extension" / "notification.jupyterlab-settings"
    news.parent.mkdir(parents=True, exist_ok=True)
    news.write_text(json.dumps({"fetchNews": "false", "checkForUpdates": False}))
    return env


def _descendants(pid):
    """PIDs of all processes below ``pid`` (read from /proc)."""
    children = {}
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            text = stat.read_text()
        except OSError:
            continue
        ppid = int(text.rsplit(")", 1)[1].split()[1])
        children.setdefault(ppid, []).append(int(stat.parent.name))
    found, todo = [], [pid]
    while todo:
        for child in children.get(todo.pop(), []):
            found.append(child)
            todo.append(child)
    return found


def _alive(pid):
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def stop_process(proc, grace_s=8.0):
    """Stop ``proc`` (started with ``start_new_session=True``) and everything it started."""
    if proc.poll() is not None:
        return
    below = _descendants(proc.pid)
    try:
        os.killpg(proc.pid, signal.SIGTERM)
    except ProcessLookupError:
        pass
    try:
        proc.wait(timeout=grace_s)
    except subprocess.TimeoutExpired:
        try:
            os.killpg(proc.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
        proc.wait(timeout=5)
    deadline = time.monotonic() + 3
    for pid in below:  # kernels: own sessions, normally shut down by the server
        while _alive(pid) and time.monotonic() < deadline:
            time.sleep(0.05)
        if _alive(pid):
            try:
                os.kill(pid, signal.SIGKILL)
            except ProcessLookupError:
                pass


class ServerFailed(RuntimeError):
    pass


class Server:
    """A running server: ``url`` (with the token if any), ``port``, ``log``."""

    def __init__(self, cmd, *, cwd, env, log_path, port, name):
        self.cmd, self.port, self.name = cmd, port, name
        self.log_path = Path(log_path)
        self._log = open(self.log_path, "wb")
        self.proc = subprocess.Popen(cmd, cwd=cwd, env=env, stdout=self._log, stderr=subprocess.STDOUT,
                                     stdin=subprocess.DEVNULL, start_new_session=True)

    def log(self):
        self._log.flush()
        return self.log_path.read_text(errors="replace")

    def wait_until_up(self, timeout_s=SERVER_START_TIMEOUT_S, path="/"):
        """Poll until an HTTP request to ``path`` answers; fail with the log if the process exits."""
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            if self.proc.poll() is not None:
                raise ServerFailed(f"{self.name} exited with code {self.proc.returncode} before answering:\n"
                                   f"$ {' '.join(map(str, self.cmd))}\n{self.log()}")
            try:
                with socket.create_connection(("127.0.0.1", self.port), timeout=0.5):
                    pass
            except OSError:
                time.sleep(0.1)
                continue
            if path is None:
                return
            try:
                with urllib.request.urlopen(f"http://127.0.0.1:{self.port}{path}", timeout=5) as r:
                    if r.status < 500:
                        return
            except urllib.error.HTTPError as e:
                if e.code < 500:
                    return
            except OSError:
                pass
            time.sleep(0.1)
        raise ServerFailed(f"{self.name} did not answer on port {self.port} within {timeout_s} s:\n{self.log()}")

    def stop(self):
        try:
            stop_process(self.proc)
        finally:
            self._log.close()


@contextmanager
def running(cmd, *, cwd, env, log_path, port, name, ready_path="/"):
    server = Server(cmd, cwd=cwd, env=env, log_path=log_path, port=port, name=name)
    try:
        server.wait_until_up(path=ready_path)
        yield server
    finally:
        server.stop()


@contextmanager
def jupyterlab(root_dir, home, log_path):
    """JupyterLab serving ``root_dir``; yields the Server with ``.token`` and ``.base``."""
    port, token = free_port(), secrets.token_hex(16)
    cmd = [str(BIN / "jupyter"), "lab", "--allow-root", "--no-browser", f"--port={port}", "--ip=127.0.0.1",
           "--ServerApp.port_retries=0", f"--IdentityProvider.token={token}", "--ServerApp.open_browser=False",
           f"--ServerApp.root_dir={root_dir}",
           "--LabApp.check_for_updates_class=jupyterlab.handlers.announcements.NeverCheckForUpdate"]
    with running(cmd, cwd=root_dir, env=server_env(home), log_path=log_path, port=port, name="JupyterLab",
                 ready_path=f"/api/status?token={token}") as server:
        server.token, server.base = token, f"http://127.0.0.1:{port}"
        yield server


@contextmanager
def voila(notebook, home, log_path, extra=(), env=None):
    """Voila serving one notebook; yields the Server with ``.base``; ``env`` adds variables."""
    port = free_port()
    cmd = [str(BIN / "voila"), str(notebook), f"--port={port}", "--no-browser", "--Voila.ip=127.0.0.1",
           "--Voila.port_retries=0", *extra]
    # only the port is polled: GET / would run the notebook in a kernel
    with running(cmd, cwd=Path(notebook).parent, env={**server_env(home), **(env or {})}, log_path=log_path,
                 port=port, name="Voila", ready_path=None) as server:
        server.base = f"http://127.0.0.1:{port}"
        yield server


# -- browser -------------------------------------------------------------------
#: Installed before any page script: timestamps of pointerup and of every
#: drawImage on a canvas (ipympl draws each new frame with drawImage).
INIT_SCRIPT = r"""
(() => {
  const draw = CanvasRenderingContext2D.prototype.drawImage;
  CanvasRenderingContext2D.prototype.drawImage = function (...args) {
    window.__craneLastDraw = performance.now();
    if (this.canvas) this.canvas.__craneDrawn = window.__craneLastDraw;
    const st = window.__craneState;
    if (st && st.figEl && st.figEl.contains(this.canvas)) st.draws.push(performance.now());
    return draw.apply(this, args);
  };
  document.addEventListener('pointerup', () => {
    const st = window.__craneState;
    if (st && st.up === null) st.up = performance.now();
  }, true);
})();
"""

#: Arms a measurement: records readout changes (time, text) and the figure's redraws (a canvas
#: drawn, or for a figure shown as <img> a DOM change), before and after the release: on a busy
#: machine the final picture may come before the browser has handled the release.
ARM_SCRIPT = r"""
([readoutEl, figEl]) => {
  if (window.__craneState && window.__craneState.observers) window.__craneState.observers.forEach(o => o.disconnect());
  const st = {up: null, draws: [], figEl, readout: [], oldText: readoutEl.innerText, observers: []};
  const mo = new MutationObserver(() => {
    const text = readoutEl.innerText;
    const last = st.readout.length ? st.readout[st.readout.length - 1][1] : st.oldText;
    if (text !== last) st.readout.push([performance.now(), text]);
  });
  mo.observe(readoutEl, {subtree: true, childList: true, characterData: true});
  st.observers.push(mo);
  if (!figEl.querySelector('canvas')) {
    const mf = new MutationObserver(() => st.draws.push(performance.now()));
    mf.observe(figEl, {subtree: true, childList: true, attributes: true});
    st.observers.push(mf);
  }
  window.__craneState = st;
}
"""


@contextmanager
def launch_chromium(user_data_dir, viewport=None, executable=None):
    """A headless Chromium driven by Playwright; yields a browser context.

    ``executable`` defaults to :func:`find_chromium`; ``viewport`` to a laptop
    screen (:data:`LAB_SCREEN`), the size a student has.
    """
    from playwright.sync_api import sync_playwright

    executable = executable or find_chromium()
    with sync_playwright() as pw:
        context = pw.chromium.launch_persistent_context(
            str(user_data_dir), executable_path=str(executable) if executable else None, headless=True,
            args=CHROMIUM_ARGS, viewport=viewport or LAB_SCREEN, device_scale_factor=1)
        try:
            context.add_init_script(INIT_SCRIPT)
            yield context
        finally:
            context.close()


# -- page helpers ------------------------------------------------------------
#: Marks the slider described by ``label``, the readout (an HTML widget whose
#: text shows a value in mm) and the figure that share the slider's nearest
#: widget box; returns what it found.
MARK_SCRIPT = r"""
(label) => {
  const sliders = [...document.querySelectorAll('.widget-slider')].filter(
      s => { const l = s.querySelector('.widget-label'); return l && l.textContent.trim().startsWith(label); });
  if (!sliders.length) return {error: 'no slider labelled ' + label};
  const slider = sliders[0];
  const isReadout = el => /\d\s*mm\b/.test(el.textContent);
  const figs = el => [...el.querySelectorAll('.jupyter-matplotlib-canvas-div, .crane-figure, .widget-output img, .jp-OutputArea-output img')];
  let box = slider.parentElement, readout = null, fig = null;
  while (box && !(readout && fig)) {
    if (!readout) readout = [...box.querySelectorAll('.widget-html, .widget-htmlmath')].find(isReadout) || null;
    if (!fig) fig = figs(box)[0] || null;
    box = box.parentElement;
  }
  document.querySelectorAll('[data-crane-test]').forEach(e => e.removeAttribute('data-crane-test'));
  slider.setAttribute('data-crane-test', 'slider');
  if (readout) readout.setAttribute('data-crane-test', 'readout');
  if (fig) { const f = fig.closest('.jupyter-matplotlib-canvas-div, .crane-figure') || fig; f.setAttribute('data-crane-test', 'figure'); }
  const canvases = fig ? [...(fig.closest('.jupyter-matplotlib-canvas-div, .crane-figure') || fig).querySelectorAll('canvas')] : [];
  const drawn = !canvases.length || canvases.some(c => c.__craneDrawn);
  return {slider: true, readout: !!readout, figure: !!fig, drawn,
          readoutText: readout ? readout.textContent : null, count: sliders.length};
}
"""


def poll(fn, timeout_s, what, interval_s=0.1):
    deadline = time.monotonic() + timeout_s
    while True:
        value = fn()
        if value:
            return value
        if time.monotonic() > deadline:
            raise AssertionError(f"timed out after {timeout_s} s waiting for {what}")
        time.sleep(interval_s)


def mark_widgets(page, label, timeout_s=60):
    """Wait for the slider labelled ``label``, its readout and its figure (drawn
    once, for an ipympl canvas); mark them.

    Afterwards ``page.locator('[data-crane-test=slider|readout|figure]')`` finds them.
    """
    last = {}

    def found():
        last.clear()
        last.update(page.evaluate(MARK_SCRIPT, label))
        return last.get("readout") and last.get("figure") and last.get("drawn")

    try:
        poll(found, timeout_s, f"the slider {label!r} with its readout and figure", 0.2)
    except AssertionError as e:
        raise AssertionError(f"{e}; last look: {last}") from None
    page.locator("[data-crane-test=figure]").wait_for(state="visible", timeout=timeout_s * 1000)
    return dict(last)


def dismiss_dialogs(page, seen):
    """Accept any JupyterLab dialog (e.g. "Select Kernel" when a run starts
    before the kernel is connected); its text is appended to ``seen``."""
    for dialog in page.locator(".jp-Dialog").all():
        try:
            seen.append(dialog.inner_text(timeout=2000).strip())
            accept = dialog.locator(".jp-Dialog-button.jp-mod-accept")
            if accept.count():
                accept.first.click(timeout=5000)
            else:
                page.keyboard.press("Escape")
        except Exception as e:  # the dialog closed by itself meanwhile
            seen.append(f"(dialog gone: {e.__class__.__name__})")


def kernel_ready(page):
    return page.evaluate(
        "() => { const i = document.querySelector('.jp-NotebookPanel .jp-Notebook-ExecutionIndicator');"
        " const bar = document.querySelector('#jp-main-statusbar');"
        " return !!i && i.getAttribute('data-status') === 'idle' && !!bar && /\\|\\s*Idle/.test(bar.textContent); }")


def run_all_cells(page, timeout_s=90):
    """Run → Run All Cells, once the kernel is connected and idle.

    Retried if no cell starts (a click right after the kernel connects can be
    lost); dialogs that pop up are accepted and their texts kept in
    ``page.crane_dialogs`` (and shown if the run never starts).
    """
    dialogs = page.crane_dialogs = []
    poll(lambda: kernel_ready(page), timeout_s, "the kernel to be connected and idle", 0.2)
    time.sleep(0.5)
    started = ("() => [...document.querySelectorAll('.jp-NotebookPanel .jp-InputPrompt')]"
               ".some(p => /\\[(\\*|\\d+)\\]/.test(p.textContent))")
    for attempt in range(3):
        dismiss_dialogs(page, dialogs)
        page.locator(".lm-MenuBar-item", has_text="Run").first.click()
        page.locator(".lm-Menu-item[data-command='runmenu:run-all']").click()
        deadline = time.monotonic() + 15
        while time.monotonic() < deadline:
            if page.evaluate(started):
                return
            if page.locator(".jp-Dialog").count():
                dismiss_dialogs(page, dialogs)
            time.sleep(0.2)
        page.keyboard.press("Escape")
    raise AssertionError(f"Run All Cells did not start any cell; dialogs seen: {dialogs}")


def wait_kernel_idle(page, timeout_s=60):
    """Wait until the notebook's kernel is idle (all queued cells have run)."""
    poll(lambda: page.evaluate(
        "() => { const i = document.querySelector('.jp-NotebookPanel .jp-Notebook-ExecutionIndicator');"
        " const busy = [...document.querySelectorAll('.jp-NotebookPanel .jp-InputPrompt')]"
        ".some(p => p.textContent.includes('[*]'));"
        " return i && i.getAttribute('data-status') === 'idle' && !busy; }"), timeout_s, "the kernel to be idle")


def wait_figures_quiet(page, quiet_s=1.0, timeout_s=30):
    """Wait until no canvas has been drawn for ``quiet_s`` (the page's figures
    are redrawn a few times while the page settles; a drag in that time is
    measured against a stray redraw)."""
    poll(lambda: page.evaluate(
        "(q) => performance.now() - (window.__craneLastDraw || 0) > q", quiet_s * 1000), timeout_s,
        f"{quiet_s} s without a figure redraw")


def scroll_to_slider(page, heading=False):
    """Scroll the marked slider to the top of the view; with ``heading``, the
    heading of the section it is in (the nearest h1-h3 in a cell above)."""
    page.evaluate("""(heading) => {
      const s = document.querySelector('[data-crane-test=slider]');
      let target = s;
      const cell = s.closest('.jp-Cell');
      for (let node = heading && cell; node && target === s; node = node.parentElement) {
        for (let c = node.previousElementSibling; c; c = c.previousElementSibling) {
          const h = [...c.querySelectorAll('h1, h2, h3')].pop() || (/^H[123]$/.test(c.tagName) ? c : null);
          if (h) { target = h; break; }
        }
      }
      target.scrollIntoView({block: 'start'});
    }""", heading)
    time.sleep(0.2)


def slider_value(page):
    """The marked slider's value as the page shows it: ``(value, readout text, aria-valuenow)``.

    The value is read from the slider's readout (the widget's ``readout_format``
    of the model value; the workbook's steps are exact in it); noUiSlider's
    ``aria-valuenow`` is rounded further and only returned as a cross-check.
    """
    text = page.locator("[data-crane-test=slider] .widget-readout").first.inner_text().strip()
    aria = page.locator("[data-crane-test=slider] .noUi-handle").first.get_attribute("aria-valuenow")
    return float(text), text, float(aria)


def readout_text(page):
    return page.locator("[data-crane-test=readout]").inner_text()


def drag_slider_to(page, fraction, steps=6):
    """Drag the marked slider's handle with the mouse to ``fraction`` of its track (0..1)."""
    handle = page.locator("[data-crane-test=slider] .noUi-handle").first
    track = page.locator("[data-crane-test=slider] .noUi-target, [data-crane-test=slider] .slider").first
    scroll_to_slider(page)  # in view of the notebook's scroller, not under its toolbar
    hb = handle.bounding_box()
    tb = track.bounding_box()
    x0, y = hb["x"] + hb["width"] / 2, hb["y"] + hb["height"] / 2
    x1 = tb["x"] + fraction * tb["width"]
    page.mouse.move(x0, y)
    page.mouse.down()
    for k in range(1, steps + 1):
        page.mouse.move(x0 + (x1 - x0) * k / steps, y)
    page.mouse.up()


#: A drag as a hand makes it: the handle pressed, one pointer move per display frame
#: (``requestAnimationFrame``, 60 a second when the page keeps up) over ``duration`` ms,
#: then the release, dispatched in the page. Playwright's mouse moves each wait for a round
#: trip to Chromium (six took 300-400 ms on the 2-core machine), slower than a hand.
HAND_DRAG_SCRIPT = r"""
async ([fraction, duration]) => {
  const root = document.querySelector('[data-crane-test=slider]');
  const handle = root.querySelector('.noUi-handle');
  const track = root.querySelector('.noUi-target, .slider');
  const hb = handle.getBoundingClientRect(), tb = track.getBoundingClientRect();
  const x0 = hb.left + hb.width / 2, y = hb.top + hb.height / 2, x1 = tb.left + fraction * tb.width;
  // as a real mouse does: a pointer event, then its mouse event (noUiSlider listens to the
  // mouse events in Chromium, the frame record to the pointer events)
  const fire = (type, x, buttons) => {
    const init = {bubbles: true, cancelable: true, composed: true, clientX: x, clientY: y,
                  button: 0, buttons, view: window};
    handle.dispatchEvent(new PointerEvent(type, {...init, pointerId: 1, pointerType: 'mouse', isPrimary: true}));
    handle.dispatchEvent(new MouseEvent(type.replace('pointer', 'mouse'), init));
  };
  fire('pointerdown', x0, 1);
  const start = performance.now();
  let moves = 0;
  await new Promise(done => {
    const step = () => {
      const f = Math.min(1, (performance.now() - start) / duration);
      fire('pointermove', x0 + (x1 - x0) * f, 1);
      moves += 1;
      if (f < 1) requestAnimationFrame(step); else done();
    };
    requestAnimationFrame(step);
  });
  fire('pointerup', x1, 0);
  return {moves, ms: performance.now() - start};
}
"""


def hand_drag_to(page, fraction, duration_s=0.25):
    """Drag the marked slider's handle to ``fraction`` of its track as a hand does: one move per
    display frame over ``duration_s`` (:data:`HAND_DRAG_SCRIPT`); returns ``{"moves", "ms"}``."""
    scroll_to_slider(page)
    return page.evaluate(HAND_DRAG_SCRIPT, [fraction, 1e3 * duration_s])


def arm(page):
    """Start a latency measurement (before the drag)."""
    page.evaluate(ARM_SCRIPT, [page.locator("[data-crane-test=readout]").element_handle(),
                               page.locator("[data-crane-test=figure]").element_handle()])


#: Whether the marked live figure shows the picture computed for its sliders as they read now:
#: the view writes the sliders' values of each scene into ``data-values`` (FigureView.show); the
#: explorer's sliders are those in the widget box above the figure, in the same order.
FIGURE_SETTLED_SCRIPT = r"""
() => {
  const box = document.querySelector('[data-crane-test=figure]');
  if (!box || box.dataset.values === undefined) return null;   // not a live figure
  let explorer = box.parentElement;
  while (explorer && !explorer.querySelector('.widget-slider')) explorer = explorer.parentElement;
  if (!explorer) return null;
  const shown = JSON.parse(box.dataset.values);
  const readouts = [...explorer.querySelectorAll('.widget-slider')].filter(s => !s.closest('.crane-figure'))
      .map(s => s.querySelector('.widget-readout')).filter(r => r).map(r => r.textContent.trim());
  if (readouts.length !== shown.length) return {ok: false, shown, readouts};
  const ok = readouts.every((text, k) => {
    const decimals = (text.split('.')[1] || '').length;
    return Math.abs(parseFloat(text) - shown[k]) <= 0.5 * Math.pow(10, -decimals) + 1e-9;
  });
  return {ok, shown, readouts};
}
"""


def figure_settled(page):
    """True when the marked live figure shows its sliders' values as they read (None: not a live figure)."""
    state = page.evaluate(FIGURE_SETTLED_SCRIPT)
    return None if state is None else bool(state["ok"])


def wait_figure_settled(page, timeout_s=120, stable_s=0.3):
    """Wait for a state, not an event: the marked live figure shows the picture for its sliders'
    values as the page reads them, and still does ``stable_s`` later (no value in flight). A busy
    machine only makes it take longer; for a figure that is not live (no ``data-values``) it
    waits until the figure has not been redrawn for ``stable_s``."""
    def settled():
        if figure_settled(page) is None:
            return page.evaluate("(q) => performance.now() - (window.__craneLastDraw || 0) > q", stable_s * 1000)
        if not figure_settled(page):
            return False
        time.sleep(stable_s)
        return figure_settled(page)

    last = {}
    try:
        poll(settled, timeout_s, "the figure to show its sliders' values", 0.05)
    except AssertionError as e:
        last = page.evaluate(FIGURE_SETTLED_SCRIPT)
        raise AssertionError(f"{e}; last look: {last}") from None


def wait_measurement(page, settled, timeout_s=120):
    """Wait, after a drag, for the state in which the page shows the new values, then report how
    long it took; returns ``{"readout_ms", "figure_ms", "final_text"}``.

    ``settled(text)`` says whether a readout text is the right one for the slider's value now
    (the package's number). The wait is on states: the live figure shows its sliders' values
    (:func:`wait_figure_settled`) and the readout text is settled and stays so; events that
    may come before the browser handles the release (the view sends values as the hand moves)
    cannot be missed. The times are reports only, from the release to the first appearance of
    the final text and to the last redraw of the figure (0 when they came before the release).
    """
    wait_figure_settled(page, timeout_s)
    poll(lambda: settled(readout_text(page)), timeout_s, "the readout to show the package's value", 0.05)
    time.sleep(0.15)  # a second readout update (if any) arrives
    final = readout_text(page)
    assert settled(final), f"the readout changed again to a wrong value: {final!r}"
    st = page.evaluate("() => { const s = window.__craneState; return {up: s.up, draws: s.draws,"
                       " readout: s.readout}; }")
    up = st["up"] if st["up"] is not None else 0.0
    t_final = next((t for t, text in st["readout"] if text.strip() == final.strip()), up)
    t_fig = st["draws"][-1] if st["draws"] else up
    return {"readout_ms": max(t_final - up, 0.0), "figure_ms": max(t_fig - up, 0.0), "final_text": final,
            "figure_redraws": len(st["draws"]), "release_seen": st["up"] is not None}


def element_png(page, selector):
    return page.locator(selector).screenshot(animations="disabled")


def changed_pixels(png_a, png_b):
    """Number of pixels that differ between two PNG screenshots (sizes must match)."""
    from PIL import Image, ImageChops

    a = Image.open(io.BytesIO(png_a)).convert("RGB")
    b = Image.open(io.BytesIO(png_b)).convert("RGB")
    if a.size != b.size:
        return a.size[0] * a.size[1]
    diff = ImageChops.difference(a, b).convert("L").point(lambda v: 255 if v else 0)
    return int(sum(diff.histogram()[255:]))


def parse_mm(text, keyword="peak girder deflection"):
    """The value in mm that the readout shows for ``keyword`` (else the first
    ``<number> mm``): returns ``(value, decimals)``."""
    lines = [line for line in text.splitlines() if line.strip()]
    candidates = [line for line in lines if keyword.lower() in line.lower()] + [text]
    for part in candidates:
        m = re.search(r"([-+]?\d+(?:\.(\d+))?)\s*mm\b", part)
        if m:
            return float(m.group(1)), len(m.group(2) or "")
    raise AssertionError(f"no value in mm in readout {text!r}")


# -- what a student sees: every figure of a notebook ---------------------------------
#: JupyterLab (a laptop screen, the file browser open) and the lecture page (a projector).
LAB_SCREEN = {"width": 1366, "height": 768}
LECTURE_SCREEN = {"width": 1280, "height": 720}
THUMBNAIL_PX = (240, 160)   #: a figure smaller than this (w, h) [px] is a thumbnail
BLANK_STD = 6.0             #: grey-level standard deviation below which a picture is blank
LECTURE_TEXT_PX = 18.0      #: smallest text inside a figure on the lecture page [px]: the page's body text

#: Kernel-side probe appended to a notebook run by nbclient: every open figure (pyplot's and the live ones),
#: its size in pixels and its smallest visible text in pixels (at the figure's dpi).
FIGURE_PROBE = r'''
import json as _json
import matplotlib.pyplot as _plt
from matplotlib.text import Text as _Text
import gc as _gc
_probe = []
_live = [o.fig for o in _gc.get_objects() if type(o).__name__ == "FigureView"]  # the explorers' figures
for _fig in [_plt.figure(_num) for _num in _plt.get_fignums()] + _live:
    _fig.draw_without_rendering()          # ticks exist only after a draw
    _texts = [t for t in _fig.findobj(_Text)
              if t.get_visible() and t.get_text().strip() and (t.axes is None or t.axes.get_visible())]
    _sizes = [t.get_fontsize() for t in _texts]
    _ticks = {id(t) for a in _fig.axes for t in a.get_xticklabels(which="both") + a.get_yticklabels(which="both")}
    _ticks |= {id(t) for a in _fig.axes for t in a.findobj(_Text) if not a.axison}
    _w, _h = _fig.get_size_inches() * _fig.dpi
    _renderer = _fig.canvas.get_renderer()
    _cut = []
    for _t in (t for t in _texts if id(t) not in _ticks):  # over the figure's edge: cut off on screen
        _e = _t.get_window_extent(_renderer)
        if _e.x0 < -2 or _e.y0 < -2 or _e.x1 > _w + 2 or _e.y1 > _h + 2:
            _cut.append(_t.get_text()[:40])
    _probe.append({"width_px": round(float(_w)), "height_px": round(float(_h)), "texts_cut": _cut,
                   "min_text_px": round(min(_sizes) * _fig.dpi / 72, 2) if _sizes else None})
print("CRANE_FIGURES " + _json.dumps(_probe))
'''


def _widget_refs(value):
    """Model ids referenced in a widget state value ("IPY_MODEL_<id>" strings)."""
    if isinstance(value, str):
        return [value[len("IPY_MODEL_"):]] if value.startswith("IPY_MODEL_") else []
    if isinstance(value, dict):
        return [ref for v in value.values() for ref in _widget_refs(v)]
    if isinstance(value, (list, tuple)):
        return [ref for v in value for ref in _widget_refs(v)]
    return []


def count_figures(nb, cells=None):
    """The number of figures an executed notebook displays: matplotlib canvases (ipympl widgets)
    and live figures (FigureView) reachable from a displayed widget (the notebook's saved widget
    state), plus images in outputs that are not widgets."""
    cells = nb.cells if cells is None else cells
    state = nb.metadata.get("widgets", {}).get("application/vnd.jupyter.widget-state+json", {}).get("state", {})
    canvases, images, seen = set(), 0, set()

    def walk(model_id):
        if model_id in seen or model_id not in state:
            return
        seen.add(model_id)
        model = state[model_id]
        if model.get("model_module") == "jupyter-matplotlib" and model.get("model_name") == "MPLCanvasModel":
            canvases.add(model_id)
        elif model.get("model_module") == "anywidget" and "first_scene" in model.get("state", {}):
            canvases.add(model_id)  # a live figure (crane.notebook.figure_view.FigureView)
        for ref in _widget_refs(model.get("state", {})):
            walk(ref)

    for cell in cells:
        for out in cell.get("outputs", []):
            data = out.get("data", {})
            view = data.get("application/vnd.jupyter.widget-view+json")
            if view:
                walk(view["model_id"])
            elif "image/png" in data or "image/svg+xml" in data:
                images += 1
    return len(canvases) + images


def notebook_figures(path, env=None, timeout_s=180):
    """What the notebook's own cells show, from a run in a fresh kernel (nbclient, no browser).

    Returns ``{"count": n, "figures": [probe of each open figure]}``, where ``n``
    is the number of figures displayed: matplotlib canvases (ipympl widgets)
    reachable from a displayed widget, plus images in the outputs. This is
    the number the browser must show; it comes from the notebook, not from a
    hand-kept list.
    """
    import nbformat
    from nbclient import NotebookClient

    nb = nbformat.read(path, as_version=4)
    nb.cells.append(nbformat.v4.new_code_cell(FIGURE_PROBE))
    saved = dict(os.environ)
    os.environ.update({"MPLBACKEND": "module://ipympl.backend_nbagg", "CRANE_TESTING": "1", **(env or {})})
    try:
        NotebookClient(nb, timeout=timeout_s, kernel_name="python3", store_widget_state=True,
                       resources={"metadata": {"path": str(Path(path).parent)}}).execute()
    finally:
        os.environ.clear()
        os.environ.update(saved)
    count = count_figures(nb, cells=nb.cells[:-1])
    probe = next(line for out in nb.cells[-1].outputs if out.get("output_type") == "stream"
                 for line in out["text"].splitlines() if line.startswith("CRANE_FIGURES "))
    return {"count": count, "figures": json.loads(probe[len("CRANE_FIGURES "):])}


#: Every figure on the page (ipympl canvases, live figures and images in outputs), what a
#: student sees of it, and the layout around it. Marks each with data-crane-fig=i.
FIGURES_SCRIPT = r"""
() => {
  const scroller = document.querySelector('.jp-NotebookPanel:not(.lm-mod-hidden) .jp-WindowedPanel-outer')
                || document.scrollingElement || document.body;
  const sr = scroller.getBoundingClientRect();
  const visible = {top: Math.max(sr.top, 0), bottom: Math.min(sr.bottom, window.innerHeight),
                   right: Math.min(sr.right, window.innerWidth)};
  const rect = el => { const r = el.getBoundingClientRect();
                       return {left: r.left, right: r.right, top: r.top, bottom: r.bottom, width: r.width, height: r.height}; };
  const overlap = (a, b) => Math.max(0, Math.min(a.right, b.right) - Math.max(a.left, b.left))
                           * Math.max(0, Math.min(a.bottom, b.bottom) - Math.max(a.top, b.top));
  const figs = [...document.querySelectorAll('.jupyter-matplotlib-canvas-div, .crane-figure, .jp-OutputArea-output img')];
  return {visibleHeight: visible.bottom - visible.top, scrollerRight: visible.right, figures: figs.map((el, i) => {
    el.setAttribute('data-crane-fig', String(i));
    const canvas = el.tagName === 'IMG' ? null : el.querySelector('canvas');
    const r = rect(el);
    const out = el.closest('.jp-OutputArea-output');
    const outRect = out ? rect(out) : {right: window.innerWidth};
    // the explorer: the nearest widget box around the figure that holds sliders
    let box = el.parentElement, sliders = [];
    while (box && box !== out) {
      sliders = [...box.querySelectorAll('.widget-slider')];
      if (sliders.length) break;
      box = box.parentElement;
    }
    const spans = sliders.map(s => { const q = rect(s);
      return {label: (s.querySelector('.widget-label') || {}).textContent || '',
              span: Math.max(q.bottom, r.bottom) - Math.min(q.top, r.top)}; });
    const mpl = el.closest('.jupyter-matplotlib');
    const toolbar = mpl ? mpl.querySelector('.jupyter-matplotlib-toolbar') : null;
    const tb = toolbar && getComputedStyle(toolbar).display !== 'none' ? rect(toolbar) : null;
    return {index: i, kind: canvas ? 'canvas' : 'image', rect: r,
            canvasPx: canvas ? [canvas.width, canvas.height] : [el.naturalWidth, el.naturalHeight],
            // CSS pixels per pixel of the figure (a live figure's scene may be shown scaled: data-scene-width)
            cssScale: el.dataset.sceneWidth ? r.width / Number(el.dataset.sceneWidth)
                      : canvas ? r.width / (canvas.width / (window.devicePixelRatio || 1)) : r.width / (el.naturalWidth || 1),
            outputRight: outRect.right, outputOverflow: out ? out.scrollWidth - out.clientWidth : 0,
            sliders: spans, toolbarOverlapPx: tb ? overlap(tb, r) : 0};
  })};
}
"""

#: Labels, buttons and toggles in the outputs whose text does not fit (cut with an ellipsis).
TRUNCATED_SCRIPT = r"""
() => [...document.querySelectorAll('.jp-OutputArea-output .widget-label, .jp-OutputArea-output button, '
                                     + '.jp-OutputArea-output .widget-toggle-button')]
  .filter(e => e.offsetParent !== null && e.scrollWidth > e.clientWidth + 1)
  .map(e => e.textContent.trim())
"""


def grey_spread(png):
    """Standard deviation of the grey levels of a PNG picture (0 for a uniform picture)."""
    from PIL import Image, ImageStat

    return float(ImageStat.Stat(Image.open(io.BytesIO(png)).convert("L")).stddev[0])


def figure_problems(info, png, visible_height, lecture=False):
    """What is wrong with one figure as a student sees it (an empty list when nothing is).

    ``info`` is one entry of :data:`FIGURES_SCRIPT`'s ``figures``; ``png`` an
    element screenshot of it (None if none could be taken).
    """
    problems = []
    w, h = info["rect"]["width"], info["rect"]["height"]
    if w < THUMBNAIL_PX[0] or h < THUMBNAIL_PX[1] or min(info["canvasPx"] or [0]) <= 0:
        problems.append(f"missing or a thumbnail: {w:.0f} x {h:.0f} px on screen, canvas {info['canvasPx']}")
    elif png is None:
        problems.append("no screenshot could be taken")
    else:
        spread = grey_spread(png)
        if spread < BLANK_STD:
            problems.append(f"blank: grey levels vary by {spread:.1f} (< {BLANK_STD})")
    if info["rect"]["right"] > info["outputRight"] + 1 or info["outputOverflow"] > 1:
        problems.append(f"cut off at the right: figure ends at {info['rect']['right']:.0f} px, "
                        f"its output at {info['outputRight']:.0f} px")
    for s in info["sliders"]:
        if s["span"] > visible_height + 1:
            problems.append(f"slider {s['label'].strip()!r} and its figure span {s['span']:.0f} px, "
                            f"more than the {visible_height:.0f} px on screen")
    if info["toolbarOverlapPx"] > 0:
        problems.append(f"the toolbar covers {info['toolbarOverlapPx']:.0f} px^2 of the figure")
    return problems


def inspect_figures(page, out_dir, prefix):
    """Every figure on the page: its info, its screenshot (saved as ``prefix_fig<i>.png``)."""
    found = page.evaluate(FIGURES_SCRIPT)
    shots = []
    for info in found["figures"]:
        try:
            png = page.locator(f"[data-crane-fig='{info['index']}']").screenshot(timeout=10_000, animations="disabled")
            (Path(out_dir) / f"{prefix}_fig{info['index']}.png").write_bytes(png)
        except Exception:  # an element of size 0 cannot be photographed
            png = None
        shots.append(png)
    found = {**page.evaluate(FIGURES_SCRIPT), "screenshots": shots}  # positions after the scrolling
    return found


@contextmanager
def launch_browser(executable=None):
    """A headless Chromium driven by Playwright; yields the Browser (one per
    thread: Playwright's sync API cannot run two at once)."""
    from playwright.sync_api import sync_playwright

    executable = executable or find_chromium()
    with sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=str(executable) if executable else None, headless=True,
                                     args=CHROMIUM_ARGS)
        try:
            yield browser
        finally:
            browser.close()


def new_context(browser, viewport):
    """A fresh browser context (no cookies, no storage) with a screen of ``viewport``."""
    context = browser.new_context(viewport=viewport, device_scale_factor=1)
    context.add_init_script(INIT_SCRIPT)
    return context


def find_chromium():
    """The browser to drive: ``$CRANE_CHROMIUM``, Debian's ``/usr/bin/chromium``, else
    Playwright's own (``playwright install chromium``); None when there is none."""
    for candidate in (os.environ.get("CRANE_CHROMIUM"), "/usr/bin/chromium"):
        if candidate and Path(candidate).exists():
            return Path(candidate)
    try:
        from playwright.sync_api import sync_playwright

        with sync_playwright() as pw:
            own = Path(pw.chromium.executable_path)
        return own if own.exists() else None
    except Exception:
        return None


# -- drag latency: every repaint of a figure while a slider is dragged -----------------
#: Installed (with :data:`INIT_SCRIPT`) by :func:`record_frames`: a checksum of
#: the marked figure's canvas after each drawImage, so that a repaint that
#: shows a new picture can be told from one that repeats the last picture.
FRAMES_SCRIPT = r"""
(() => {
  const draw = CanvasRenderingContext2D.prototype.drawImage;
  CanvasRenderingContext2D.prototype.drawImage = function (...args) {
    const out = draw.apply(this, args);
    const rec = window.__craneFrames;
    if (rec && rec.figEl && this.canvas && rec.figEl.contains(this.canvas) && this.canvas.width > 0) {
      const t = performance.now();
      const px = new Uint32Array(this.getImageData(0, 0, this.canvas.width, this.canvas.height).data.buffer);
      let h = 2166136261 >>> 0;
      for (let i = 0; i < px.length; i += 3) h = Math.imul(h ^ px[i], 16777619) >>> 0;
      const k = rec.figEl.dataset ? parseFloat(rec.figEl.dataset.kernelMs) : NaN;  // a live figure's kernel time
      const p = rec.figEl.dataset ? parseFloat(rec.figEl.dataset.paintMs) : NaN;  // and the page's paint of it
      const r = rec.figEl.dataset ? parseFloat(rec.figEl.dataset.received) : NaN;  // when its message came
      rec.frames.push([t, h, Number.isFinite(k) ? k : null, Number.isFinite(p) ? p : null, Number.isFinite(r) ? r : null]);
    }
    return out;
  };
  const note = kind => () => { const rec = window.__craneFrames; if (rec) rec[kind].push(performance.now()); };
  document.addEventListener('pointerdown', note('down'), true);
  document.addEventListener('pointermove', note('moves'), true);
  document.addEventListener('pointerup', note('up'), true);
})();
"""

#: Marks the ``index``-th slider of the page (data-crane-test=slider) and the
#: figure canvas of its explorer (data-crane-test=figure); returns their labels.
MARK_INDEX_SCRIPT = r"""
(index) => {
  const sliders = [...document.querySelectorAll('.widget-slider')];
  const slider = sliders[index];
  if (!slider) return {error: 'no slider ' + index, count: sliders.length};
  let box = slider.parentElement, fig = null;
  while (box && !fig) { fig = box.querySelector('.jupyter-matplotlib-canvas-div, .crane-figure'); box = box.parentElement; }
  document.querySelectorAll('[data-crane-test]').forEach(e => e.removeAttribute('data-crane-test'));
  slider.setAttribute('data-crane-test', 'slider');
  if (fig) fig.setAttribute('data-crane-test', 'figure');
  const label = (slider.querySelector('.widget-label') || {}).textContent || '';
  return {label: label.trim(), figure: !!fig, count: sliders.length};
}
"""

SLIDER_LABELS_SCRIPT = r"""
() => [...document.querySelectorAll('.widget-slider')].map(s => ((s.querySelector('.widget-label') || {}).textContent || '').trim())
"""


def record_frames(context):
    """Install :data:`FRAMES_SCRIPT` in every page of ``context`` opened afterwards."""
    context.add_init_script(FRAMES_SCRIPT)


def arm_frames(page):
    """Start recording the marked figure's repaints and the pointer events."""
    page.evaluate("(figEl) => { window.__craneFrames = {figEl, frames: [], down: [], moves: [], up: []}; }",
                  page.locator("[data-crane-test=figure]").element_handle())


def frames_quiet(page, quiet_s=0.4, timeout_s=10):
    """Wait until the marked figure has not been repainted for ``quiet_s``; returns the record."""
    deadline = time.monotonic() + timeout_s
    while True:
        rec = page.evaluate("(q) => { const r = window.__craneFrames; const last = r.frames.length ?"
                            " r.frames[r.frames.length - 1][0] : Math.max(...r.up, 0);"
                            " return performance.now() - last > q ? r : null; }", quiet_s * 1000)
        if rec or time.monotonic() > deadline:
            return rec or page.evaluate("() => { const r = window.__craneFrames; return {...r, figEl: null}; }")
        time.sleep(0.05)


def frame_stats(rec, before_hash=None):
    """What one drag did to the figure, from a :func:`frames_quiet` record.

    - ``first_ms``: release to the first repaint after it (the figure's
      first reaction, as the issue measured it);
    - ``final_ms``: the last input (the last pointer move or the release) to
      the repaint that first showed the final picture (0 when it was shown
      before the release);
    - ``repaints``: repaints during the drag (down to up) that showed a new picture;
    - ``identical_after``: repaints after the final picture that repeat it;
    - ``kernel_ms``: a live figure's kernel-side time of each change painted (update and scene);
    - ``paint_ms``: the page's time to paint each of them (``data-paint-ms``);
    - ``to_message_ms``, ``message_to_picture_ms``: the final picture's time split at the
      arrival of its message (``data-received``): the kernel and the way there and back, then the
      page (waiting for a display frame, painting).
    """
    frames, up = rec["frames"], rec["up"][-1] if rec["up"] else None
    down = rec["down"][0] if rec["down"] else None
    last_input = max([*(rec["moves"] or [0]), up or 0])
    changed, previous = [], before_hash
    for t, h, *_ in frames:
        if h != previous:
            changed.append((t, h))
        previous = h
    final_hash = frames[-1][1] if frames else before_hash
    final_t = next((t for t, h in reversed(changed) if h == final_hash), None)
    after = [t for t, *_ in frames if up is not None and t >= up]
    kernel = [f[2] for f in frames if len(f) > 2 and f[2] is not None]
    paint = [f[3] for f in frames if len(f) > 3 and f[3] is not None]
    # of the final picture: from the last input to its message, and from the message to the picture
    final = next((f for f in frames if f[0] == final_t), None) if final_t is not None else None
    came = final[4] if final is not None and len(final) > 4 else None
    return {
        "first_ms": (after[0] - up) if after else None,
        "final_ms": max(final_t - last_input, 0.0) if final_t is not None else 0.0,
        "repaints": sum(1 for t, _ in changed if down is not None and down <= t <= (up or t)),
        "frames": len(frames),
        "identical_after": sum(1 for t, h, *_ in frames if final_t is not None and t > final_t and h == final_hash),
        "kernel_ms": kernel,
        "paint_ms": paint,
        "to_message_ms": (came - last_input) if came is not None else None,
        "message_to_picture_ms": (final_t - came) if came is not None else None,
        "drag_ms": (up - down) if up is not None and down is not None else None,
        "final_hash": final_hash,
    }


def slow_drag_to(page, fraction, duration_s=1.0, steps=50):
    """Drag the marked slider's handle to ``fraction`` of its track over ``duration_s``
    (``steps`` mouse moves evenly spread), then release."""
    handle = page.locator("[data-crane-test=slider] .noUi-handle").first
    track = page.locator("[data-crane-test=slider] .noUi-target, [data-crane-test=slider] .slider").first
    scroll_to_slider(page)
    hb, tb = handle.bounding_box(), track.bounding_box()
    x0, y = hb["x"] + hb["width"] / 2, hb["y"] + hb["height"] / 2
    x1 = tb["x"] + fraction * tb["width"]
    page.mouse.move(x0, y)
    page.mouse.down()
    start = time.monotonic()
    for k in range(1, steps + 1):
        page.mouse.move(x0 + (x1 - x0) * k / steps, y)
        pause = start + duration_s * k / steps - time.monotonic()
        if pause > 0:
            time.sleep(pause)
    page.mouse.up()


def current_frame_hash(page):
    """Checksum of the marked figure's canvas as it is now (as :data:`FRAMES_SCRIPT` computes it)."""
    return page.evaluate(r"""() => {
      const c = document.querySelector('[data-crane-test=figure] canvas');
      const px = new Uint32Array(c.getContext('2d').getImageData(0, 0, c.width, c.height).data.buffer);
      let h = 2166136261 >>> 0;
      for (let i = 0; i < px.length; i += 3) h = Math.imul(h ^ px[i], 16777619) >>> 0;
      return h; }""")


def goto(page, url, timeout_s=240):
    """Open ``url``; return once the server has answered (``commit``), not at the page's load
    event. A Voila page loads only after its notebook has run (notebook 08's maps: 30 s and more
    on a busy machine), longer than any fixed wait for an event; what a test needs is then waited
    for as a state (a figure there, a slider marked), with a timeout of its own."""
    page.goto(url, wait_until="commit", timeout=timeout_s * 1000)


def open_in_lab(page, server, notebook):
    """Open ``notebook`` in JupyterLab, Run All Cells, and wait for the kernel to be idle."""
    # a workspace of its own: JupyterLab restores no tab of an earlier page on the same server
    goto(page, f"{server.base}/lab/workspaces/{secrets.token_hex(4)}/tree/{notebook}?token={server.token}")
    page.locator(".jp-NotebookPanel:not(.lm-mod-hidden)").first.wait_for(timeout=240_000)
    run_all_cells(page)
    wait_kernel_idle(page, timeout_s=180)


def wait_figures_drawn(page, timeout_s=90):
    """Wait until every figure canvas on the page has a size and none has been repainted for a second."""
    poll(lambda: page.evaluate("() => { const c = [...document.querySelectorAll("
                               "'.jupyter-matplotlib-canvas-div canvas, .crane-figure canvas')];"
                               " return c.length > 0 && c.every(x => x.width > 0); }"),
         timeout_s, "the figures to be drawn", 0.3)
    wait_figures_quiet(page, quiet_s=1.0, timeout_s=60)


#: The painted scene of the marked live figure: its markers and its texts with numbers
#: (``crane/notebook/figure_view.js`` keeps what it painted on the element).
PAINTED_SCRIPT = r"""
() => {
  const box = document.querySelector('[data-crane-test=figure]');
  const scene = box && box.__craneScene;
  if (!scene) return null;
  const xy = v => { const b = v.buffer || v; return Array.from(new Float32Array(b.slice ? b.slice(v.byteOffset || 0, (v.byteOffset || 0) + v.byteLength) : b)); };
  const out = {frame: scene.frame, markers: [], texts: []};
  for (const item of scene.items) {
    if (item.k === 'markers') out.markers.push({marker: item.marker, xy: xy(item.xy)});
    if (item.k === 'text') out.texts.push({text: item.lines.map(r => r.map(x => x[0]).join('')).join(' '),
                                           x: item.x, y: item.y, ha: item.ha, va: item.va, group: item.group || null});
  }
  return out;
}
"""

