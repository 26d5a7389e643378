"""End to end: the course as a student meets it, in JupyterLab in a real (headless) browser.

``python -m slamcourse lab DIR`` (the README's first command) makes a work folder whose path has
spaces and non-ASCII characters and serves it on 127.0.0.1 with a random free port and a token
(from a private Jupyter config folder); Playwright drives the first browser found: Debian's
``/usr/bin/chromium``, Playwright's own (``python -m playwright install --with-deps chromium``),
or Google Chrome. What a student would see is checked:

- 00: a Chinese term of the glossary is drawn with a real CJK glyph, not a missing-glyph box;
- 04, before Run: the gimbal cell shows a picture (the PNG stored beside the widget);
- 04, after Run All: no error output, math rendered by MathJax (markdown and sympy), figures;
  the pitch slider moved to 90 deg changes the readout, redraws the figure and shows the
  gimbal-lock warning, and the figure stays at least 350 px wide;
- 06, after Run All: the pose viewer's sliders redraw it;
- 07, before Run: the calculator cell shows its first result;
- 04, 06 and 07: no rendered markdown table is wider than its cell, at 1400 px with the file
  browser open;
- a page of ``slamcourse site``, served locally with every other request blocked, shows math.

Runs with ``python -m pytest -m browser``, and in the plain suite whenever a browser and
Playwright are installed (``.ci/run`` installs them).
"""

import contextlib
import functools
import http.server
import json
import os
import secrets
import shutil
import signal
import socket
import subprocess
import sys
import threading
import time
import urllib.request
from pathlib import Path

import pytest

#: Where a browser is looked for, after Debian's chromium and Playwright's own chromium.
CHROME = ["google-chrome", "google-chrome-stable", "chrome", "chromium-browser",
          "/Applications/Google Chrome.app/Contents/MacOS/Google Chrome",
          r"C:\Program Files\Google\Chrome\Application\chrome.exe"]
CHROMIUM_FLAGS = ["--no-sandbox", "--disable-gpu", "--disable-background-networking",
                  "--disable-component-update", "--disable-sync", "--no-first-run"]
LAB_SETTINGS = {  # private user settings: no news prompt, every cell rendered in the DOM
    "@jupyterlab/apputils-extension/notification.jupyterlab-settings":
        {"fetchNews": "false", "checkForUpdates": False},
    "@jupyterlab/notebook-extension/tracker.jupyterlab-settings": {"windowingMode": "none"},
}
VIEWPORT = {"width": 1400, "height": 1000}
#: A term of 00's glossary, and a character no font has (unassigned): a missing-glyph box.
CHINESE_TERM = "旋转矩阵"
MISSING_GLYPH = "\u0378"
MIN_GIMBAL_WIDTH = 350  # px


def _playwright_chromium() -> str | None:
    """Playwright's own chromium, if ``playwright install chromium`` has put it in place."""
    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        path = p.chromium.executable_path
    return path if path and Path(path).is_file() else None


@functools.cache
def find_browser() -> str | None:
    """The first browser found: /usr/bin/chromium, Playwright's chromium, Google Chrome."""
    if Path("/usr/bin/chromium").is_file():
        return "/usr/bin/chromium"
    own = _playwright_chromium()
    if own:
        return own
    for name in CHROME:
        found = shutil.which(name) or (name if Path(name).is_file() else None)
        if found:
            return found
    return None


def _missing() -> str | None:
    """Why the browser test cannot run here, or None."""
    try:
        import playwright.sync_api  # noqa: F401
    except ImportError:
        return "playwright for Python is not installed (pip install -r requirements-browser.txt)"
    if find_browser() is None:
        return ("no browser: none of /usr/bin/chromium, Playwright's chromium (python -m "
                "playwright install --with-deps chromium) or Google Chrome is installed")
    return None


pytestmark = [pytest.mark.browser,
              pytest.mark.skipif(_missing() is not None, reason=str(_missing()))]


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _wait_until_up(url: str, proc: subprocess.Popen, log: Path, seconds: float = 90) -> None:
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        if proc.poll() is not None:
            raise RuntimeError(f"JupyterLab exited with {proc.returncode}:\n{log.read_text()}")
        try:
            with urllib.request.urlopen(url, timeout=2) as response:
                json.load(response)
                return
        except OSError:
            time.sleep(0.5)
    raise RuntimeError(f"JupyterLab did not answer within {seconds} s:\n{log.read_text()}")


def _stop(proc: subprocess.Popen) -> None:
    """Stop ``slamcourse lab`` and the JupyterLab it started (its process group or tree)."""
    if os.name == "posix":
        os.killpg(proc.pid, signal.SIGTERM)
    else:
        subprocess.run(["taskkill", "/T", "/F", "/PID", str(proc.pid)], capture_output=True)
    try:
        proc.wait(timeout=20)
    except subprocess.TimeoutExpired:
        if os.name == "posix":
            os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()


def _private_jupyter(folder: Path, port: int, token: str) -> dict:
    """Environment for a JupyterLab of the test's own: settings, config, runtime, IPython."""
    for name, values in LAB_SETTINGS.items():
        path = folder / "lab-settings" / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(json.dumps(values))
    config = folder / "config"
    config.mkdir()
    server = {"ip": "127.0.0.1", "port": port, "port_retries": 0, "open_browser": False,
              "allow_root": True}
    (config / "jupyter_server_config.json").write_text(json.dumps(
        {"ServerApp": server, "IdentityProvider": {"token": token}}))
    return dict(os.environ, JUPYTERLAB_SETTINGS_DIR=str(folder / "lab-settings"),
                JUPYTERLAB_WORKSPACES_DIR=str(folder / "workspaces"),
                JUPYTER_CONFIG_DIR=str(config), JUPYTER_RUNTIME_DIR=str(folder / "runtime"),
                IPYTHONDIR=str(folder / "ipython"))


@pytest.fixture(scope="module")
def jupyterlab(tmp_path_factory):
    """``python -m slamcourse lab`` on a new work folder; stopped whatever happens."""
    tmp = tmp_path_factory.mktemp("browser")
    work = tmp / "my work 工作 été"
    port, token = _free_port(), secrets.token_hex(16)
    env = _private_jupyter(tmp, port, token)
    log = tmp / "jupyterlab.log"
    with open(log, "w") as out:
        proc = subprocess.Popen([sys.executable, "-m", "slamcourse", "lab", str(work)],
                                stdout=out, stderr=subprocess.STDOUT, env=env,
                                start_new_session=True)
    try:
        base = f"http://127.0.0.1:{port}"
        _wait_until_up(f"{base}/api/status?token={token}", proc, log)
        assert (work / "00_start_here.ipynb").is_file(), "lab did not make the work folder"
        yield base, token
    finally:
        _stop(proc)


@pytest.fixture(scope="module")
def browser():
    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        chromium = p.chromium.launch(executable_path=find_browser(), args=CHROMIUM_FLAGS)
        try:
            yield chromium
        finally:
            chromium.close()


IDLE = ("() => (document.querySelector('#jp-main-statusbar') || {innerText: ''})"
        ".innerText.includes('Idle')")
ALL_RAN = """() => {
    const prompts = [...document.querySelectorAll('.jp-CodeCell .jp-InputPrompt')];
    return prompts.length > 0 && prompts.every(p => /\\[\\d+\\]/.test(p.innerText));
}"""
#: Rendered markdown whose content is wider than the cell: [width, cell width, start of text].
OVERFLOWING_TABLES = """() => [
    ...document.querySelectorAll('.jp-MarkdownCell .jp-RenderedMarkdown')]
    .filter(md => md.querySelector('table') && md.scrollWidth > md.clientWidth)
    .map(md => [md.scrollWidth, md.clientWidth, md.innerText.slice(0, 60)])"""


@contextlib.contextmanager
def _notebook(browser, jupyterlab, notebook: str):
    """A page with ``notebook`` open in JupyterLab, its kernel idle; closed afterwards."""
    base, token = jupyterlab
    page = browser.new_page(viewport=VIEWPORT)
    try:
        page.goto(f"{base}/lab/tree/{notebook}?reset&token={token}")  # no tab of a test before
        page.wait_for_function(IDLE, timeout=120_000)
        page.wait_for_selector(".jp-MarkdownCell .jp-RenderedMarkdown", timeout=60_000)
        yield page
    finally:
        page.close()


def _run_all(page) -> None:
    """Run > Run All Cells; wait until every cell ran; no cell wrote to stderr."""
    page.locator(".lm-MenuBar-itemLabel", has_text="Run").first.click()
    page.locator(".lm-Menu-itemLabel", has_text="Run All Cells").first.click()
    page.wait_for_function(ALL_RAN, timeout=240_000)
    page.wait_for_function(IDLE, timeout=120_000)
    stderr = page.locator('[data-mime-type="application/vnd.jupyter.stderr"]')
    assert stderr.count() == 0, stderr.first.inner_text()


def _assert_widget_cell_shows_a_picture(page, code: str) -> None:
    """The (last) code cell containing ``code`` shows an image, not a widget's text repr."""
    cell = page.locator(".jp-CodeCell", has_text=code).last
    cell.scroll_into_view_if_needed()
    assert cell.locator(".jp-OutputArea-output img").count() >= 1, f"no picture: {code}"
    assert "Box(children=" not in cell.inner_text()


def _move_slider(page, name: str, key: str, presses: int = 1) -> None:
    """Move the slider ``name`` by keyboard (``ArrowRight``, ``End``, ...) as a student would."""
    slider = page.locator(".widget-slider", has_text=name).first
    slider.scroll_into_view_if_needed()
    slider.locator(".noUi-handle").first.focus()
    for _ in range(presses):
        page.keyboard.press(key)


def _wait_for_new_figure(page, before: str) -> None:
    page.wait_for_function(
        "([s]) => { const i = document.querySelector('.widget-output img');"
        " return i && i.getAttribute('src') !== s; }", arg=[before], timeout=30_000)


def test_chinese_glossary_term_is_drawn_with_a_real_glyph(browser, jupyterlab):
    with _notebook(browser, jupyterlab, "00_start_here.ipynb") as page:
        # true when the font is installed, but also for a family the page never declared: the
        # widths below are what prove the glyphs
        assert page.evaluate("() => document.fonts.check('16px \"Noto Sans CJK SC\"')")
        measured = page.evaluate("""([term, missing]) => {
            const cell = [...document.querySelectorAll('.jp-RenderedMarkdown td')]
                .find(td => td.innerText.trim() === term);
            if (!cell) return null;
            const width = text => {
                const span = document.createElement('span');
                span.textContent = text;
                cell.appendChild(span);
                const w = span.getBoundingClientRect().width;
                span.remove();
                return w;
            };
            return [width(term), width(missing.repeat(term.length)),
                    parseFloat(getComputedStyle(cell).fontSize)];
        }""", [CHINESE_TERM, MISSING_GLYPH])
        assert measured is not None, f"{CHINESE_TERM} not found in 00's glossary"
        term, boxes, em = measured
        assert abs(term - boxes) > 1, f"{CHINESE_TERM} drawn as missing-glyph boxes"
        assert abs(term - len(CHINESE_TERM) * em) < 1  # CJK glyphs are full width: 1 em each


def test_gimbal_notebook_before_and_after_run(browser, jupyterlab, tmp_path):
    with _notebook(browser, jupyterlab, "04_euler_angles_gimbal_lock.ipynb") as page:
        _assert_widget_cell_shows_a_picture(page, "gimbal_widget(")   # before Run
        assert page.evaluate(OVERFLOWING_TABLES) == []

        _run_all(page)
        page.screenshot(path=str(tmp_path / "04-run-all.png"))
        assert page.locator(".jp-CodeCell").count() > 5
        assert page.locator(".jp-MarkdownCell mjx-container").count() > 0, "markdown math"
        assert page.locator(".jp-OutputArea-output mjx-container").count() > 0, "sympy output"
        assert page.locator(".jp-OutputArea-output img").count() > 0, "no figure shown"

        readout = page.locator(".widget-html").first
        figure = page.locator(".widget-output img").first
        before_text, before_img = readout.inner_text(), figure.get_attribute("src")
        _move_slider(page, "pitch", "End")               # to the end of the range: 90 deg
        page.wait_for_function(
            "() => document.querySelector('.widget-html').innerText.includes('Gimbal lock')",
            timeout=30_000)
        assert readout.inner_text() != before_text
        _wait_for_new_figure(page, before_img)
        page.screenshot(path=str(tmp_path / "04-pitch-90.png"))
        assert "pitch (deg)" in page.locator(".widget-slider", has_text="pitch").first.inner_text()
        assert "90.0" in page.locator(".widget-slider", has_text="pitch").first.inner_text()
        for box in (page.locator(".widget-output").first.bounding_box(), figure.bounding_box()):
            assert box["width"] >= MIN_GIMBAL_WIDTH, f"gimbal figure {box['width']} px wide"
        assert "-0.0000" not in readout.inner_text()


def test_pose_viewer_notebook(browser, jupyterlab, tmp_path):
    with _notebook(browser, jupyterlab, "06_practice_numpy.ipynb") as page:
        _assert_widget_cell_shows_a_picture(page, "pose_viewer(")     # before Run
        overflowing = page.evaluate(OVERFLOWING_TABLES)
        _run_all(page)
        before = page.locator(".widget-output img").first.get_attribute("src")
        _move_slider(page, "yaw", "ArrowRight", presses=4)
        _wait_for_new_figure(page, before)
        page.screenshot(path=str(tmp_path / "06-slider-moved.png"))
        assert overflowing == [], f"markdown tables wider than their cell: {overflowing}"


def test_summary_notebook_before_run(browser, jupyterlab):
    with _notebook(browser, jupyterlab, "07_summary_conversions.ipynb") as page:
        calculator = page.locator(".jp-CodeCell", has_text="calculator_widget()").last
        calculator.scroll_into_view_if_needed()
        shown = calculator.locator(".jp-OutputArea-output").last.inner_text()
        assert "calculator: euler-zyx -30 20 10" in shown and "Box(children=" not in shown
        overflowing = page.evaluate(OVERFLOWING_TABLES)
        assert overflowing == [], f"markdown tables wider than their cell: {overflowing}"


class _QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


def test_site_page_renders_math_with_the_network_blocked(browser, tmp_path):
    from slamcourse.course.site import build_site

    build_site(tmp_path / "site")
    handler = functools.partial(_QuietHandler, directory=str(tmp_path / "site"))
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    base = f"http://127.0.0.1:{server.server_address[1]}/"
    blocked = []
    page = browser.new_page(viewport=VIEWPORT)
    try:
        def only_the_site(route):
            if route.request.url.startswith(base):
                route.continue_()
            else:
                blocked.append(route.request.url)
                route.abort()

        page.route("**/*", only_the_site)
        page.goto(base + "00_start_here.html")
        page.wait_for_function("() => document.querySelectorAll('.MathJax, .MathJax_Display')"
                               ".length > 10", timeout=60_000)
        assert page.locator(".MathJax_Error, .merror").count() == 0
        assert blocked == []   # the page asked for nothing outside the site
        page.goto(base + "04_euler_angles_gimbal_lock.html")
        gimbal = page.locator(".jp-CodeCell", has_text="gimbal_widget(").last
        assert gimbal.locator(".jp-OutputArea-output img").count() >= 1
    finally:
        page.close()
        server.shutdown()
        server.server_close()
