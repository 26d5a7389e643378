"""End to end: the course as a student meets it, in JupyterLab and in the static site, in a real
(headless) browser.

``python -m slamcourse lab DIR`` (the README's first command) makes a work folder whose path has
spaces and non-ASCII characters and serves it on 127.0.0.1 with a random free port and a token
(from a private Jupyter config folder); Playwright drives the first browser found: Debian's
``/usr/bin/chromium``, Playwright's own (``python -m playwright install --with-deps chromium``),
or Google Chrome. One JupyterLab and one browser serve every test. What a student would see is
checked, on every notebook, with every request outside JupyterLab blocked:

- before Run: every formula of the notebook (markdown and stored sympy output) is rendered by
  JupyterLab's MathJax, none is an error, every web font loads, and each view's cell shows its
  picture; no request fails, is refused or finds no file;
- after Run All: no error and no stderr output, the formulas still all rendered, and no printed
  line (a ``pre`` of an output) wraps, at 1400 px with the file browser open nor at 1024 px with
  it closed; no rendered markdown table is wider than its cell;
- every interactive view fits a 1400 x 900 screen: scrolled to its top, its sliders, figure,
  readout and notes are all inside the visible notebook at once;
- 00: a Chinese term of the glossary is drawn with a real CJK glyph, not a missing-glyph box;
- a Chinese notebook (01, copied by ``start --lang zh`` into the work folder's ``中文/``): its
  formulas render before and after Run All, its Chinese text is drawn with real CJK glyphs, no
  printed line wraps, and a wrong answer typed into its first exercise gets a "not yet right"
  check line;
- 04: the pitch slider moved to 90 deg changes the readout, redraws the figure and shows the
  gimbal-lock warning, and the figure stays at least 350 px wide; 06: the pose viewer's sliders
  redraw it, and at pitch 90 deg with its lock note it still fits; 07, before Run: the
  calculator cell shows its first result.

And on every page of ``python -m slamcourse site``, served locally with every other request
blocked: no request fails or is refused (no missing file), every web font loads (no fallback
font), no formula is an error or drawn in a fallback font, the page has as many formulas as its
notebook, and the header links back to the index; the index and a notebook page fit a phone's
width (390 px). The same for the Chinese pages (``zh/``), whose language switch leads back to
the English page.

Runs with ``python -m pytest -m browser``, and in the plain suite whenever a browser and
Playwright are installed (``.ci/run`` installs them).
"""

import contextlib
import functools
import http.server
import json
import os
import re
import secrets
import shutil
import signal
import socket
import subprocess
import sys
import threading
import time
import urllib.parse
import urllib.request
from pathlib import Path

import nbformat
import pytest

from slamcourse.course.files import course_root

#: Where a browser is looked for, after Debian's chromium and Playwright's own chromium.
CHROME = [
    "google-chrome",
    "google-chrome-stable",
    "chrome",
    "chromium-browser",
    "/Applications/Google Chrome.app/Contents/MacOS/Google Chrome",
    r"C:\Program Files\Google\Chrome\Application\chrome.exe",
]
CHROMIUM_FLAGS = [
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
]
LAB_SETTINGS = {  # private user settings: no news prompt, every cell rendered in the DOM
    "@jupyterlab/apputils-extension/notification.jupyterlab-settings": {
        "fetchNews": "false",
        "checkForUpdates": False,
    },
    "@jupyterlab/notebook-extension/tracker.jupyterlab-settings": {"windowingMode": "none"},
}
#: The screen of the checks: 1400 x 900 with the file browser open, then 1024 px with it closed;
#: and a phone for the site.
VIEWPORT = {"width": 1400, "height": 900}
NARROW = {"width": 1024, "height": 900}
PHONE = {"width": 390, "height": 844}
#: A term of 00's glossary, and a character no font has (unassigned): a missing-glyph box.
CHINESE_TERM = "旋转矩阵"
MISSING_GLYPH = "\u0378"
MIN_GIMBAL_WIDTH = 350  # px
NOTEBOOKS = sorted(p.name for p in course_root().glob("[0-9][0-9]_*.ipynb"))
#: The Chinese notebook the test runs, in the work folder's folder of the Chinese edition; a
#: wrong answer to its first exercise (the rotation forgotten), typed into the answer cell.
CHINESE_FOLDER = "中文"
CHINESE_NOTEBOOK = "01_points_vectors_frames.ipynb"
WRONG_ANSWER = "def body_to_world_2d(x, y, theta, p_body):\n    return np.asarray(p_body) + [x, y]"

#: A formula as JupyterLab and MathJax find it: ``$$...$$`` or ``$...$`` (not ``\$``), outside
#: code.
_MATH = re.compile(r"(?<!\\)\$\$(.+?)(?<!\\)\$\$|(?<![\\$])\$(?!\$)(.+?)(?<![\\$])\$", re.S)
_CODE = re.compile(r"^(```|~~~).*?^\1[^\n]*$|`[^`\n]*`", re.S | re.M)


def _formulas_in(text: str) -> int:
    return len(_MATH.findall(_CODE.sub("", text)))


def formula_count(path: Path) -> int:
    """The formulas of a notebook: in its markdown cells and in the outputs it shows (HTML,
    markdown or LaTeX, the first of these that an output has)."""
    count = 0
    for cell in nbformat.read(path, as_version=4).cells:
        if cell.cell_type == "markdown":
            count += _formulas_in(cell.source)
        for output in cell.get("outputs", []):
            data = output.get("data", {})
            shown = next(
                (data[m] for m in ("text/html", "text/markdown", "text/latex") if m in data), ""
            )
            count += _formulas_in(shown)
    return count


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
        return (
            "no browser: none of /usr/bin/chromium, Playwright's chromium (python -m "
            "playwright install --with-deps chromium) or Google Chrome is installed"
        )
    return None


pytestmark = [
    pytest.mark.browser,
    pytest.mark.skipif(_missing() is not None, reason=str(_missing())),
]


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
    server = {
        "ip": "127.0.0.1",
        "port": port,
        "port_retries": 0,
        "open_browser": False,
        "allow_root": True,
    }
    (config / "jupyter_server_config.json").write_text(
        json.dumps({"ServerApp": server, "IdentityProvider": {"token": token}})
    )
    return dict(
        os.environ,
        JUPYTERLAB_SETTINGS_DIR=str(folder / "lab-settings"),
        JUPYTERLAB_WORKSPACES_DIR=str(folder / "workspaces"),
        JUPYTER_CONFIG_DIR=str(config),
        JUPYTER_RUNTIME_DIR=str(folder / "runtime"),
        IPYTHONDIR=str(folder / "ipython"),
    )


@pytest.fixture(scope="module")
def jupyterlab(tmp_path_factory):
    """``python -m slamcourse lab`` on a new work folder; stopped whatever happens."""
    tmp = tmp_path_factory.mktemp("browser")
    work = tmp / "my work 工作 été"
    port, token = _free_port(), secrets.token_hex(16)
    env = _private_jupyter(tmp, port, token)
    log = tmp / "jupyterlab.log"
    with open(log, "w") as out:
        proc = subprocess.Popen(
            [sys.executable, "-m", "slamcourse", "lab", str(work)],
            stdout=out,
            stderr=subprocess.STDOUT,
            env=env,
            start_new_session=True,
        )
    try:
        base = f"http://127.0.0.1:{port}"
        _wait_until_up(f"{base}/api/status?token={token}", proc, log)
        assert (work / "00_start_here.ipynb").is_file(), "lab did not make the work folder"
        subprocess.run(
            [
                sys.executable,
                "-m",
                "slamcourse",
                "start",
                "--lang",
                "zh",
                str(work / CHINESE_FOLDER),
            ],
            check=True,
            capture_output=True,
            env=env,
        )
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


IDLE = (
    "() => (document.querySelector('#jp-main-statusbar') || {innerText: ''})"
    ".innerText.includes('Idle')"
)
ALL_RAN = """() => {
    const prompts = [...document.querySelectorAll('.jp-CodeCell .jp-InputPrompt')];
    return prompts.length > 0 && prompts.every(p => /\\[\\d+\\]/.test(p.innerText));
}"""
#: The formulas MathJax drew, those it could not (errors, characters of a fallback font). Chinese
#: words in a formula's \text{...} are drawn by the page's CJK font (MathJax has no CJK glyphs:
#: an mjx-utext of CJK characters and full-width punctuation only), as JupyterLab draws them.
MATH_STATE = """(root) => {
    const scope = document.querySelector(root) || document;
    const cjk = /^[\\s\\u3000-\\u303f\\u4e00-\\u9fff\\uff00-\\uffef]+$/;
    const text = [...scope.querySelectorAll('mjx-merror, mjx-utext')]
        .filter(e => !(e.tagName === 'MJX-UTEXT' && cjk.test(e.textContent)))
        .map(e => e.closest('mjx-container').textContent.slice(0, 60));
    const body = scope.innerText || '';
    if (body.includes('Math Processing Error')) text.push('Math Processing Error');
    if (body.includes('Math input error')) text.push('Math input error');
    return {count: scope.querySelectorAll('mjx-container').length, bad: text};
}"""
#: Rendered markdown whose content is wider than the cell: [width, cell width, start of text].
OVERFLOWING_TABLES = """() => [
    ...document.querySelectorAll('.jp-MarkdownCell .jp-RenderedMarkdown')]
    .filter(md => md.querySelector('table') && md.scrollWidth > md.clientWidth)
    .map(md => [md.scrollWidth, md.clientWidth, md.innerText.slice(0, 60)])"""
#: Printed output (a ``pre``) shown on more lines than it has: the lines that wrap. The height
#: of one and of two lines is measured on an empty copy of the same ``pre``.
WRAPPED_LINES = r"""() => {
    const found = [];
    for (const pre of document.querySelectorAll('.jp-OutputArea-output pre')) {
        if (!pre.offsetParent) continue;
        const probe = pre.cloneNode(false);
        probe.style.visibility = 'hidden';
        pre.parentNode.appendChild(probe);
        probe.textContent = 'x';
        const one = probe.getBoundingClientRect().height;
        probe.textContent = 'x\nx';
        const step = probe.getBoundingClientRect().height - one;
        probe.remove();
        const lines = pre.textContent.replace(/\n$/, '').split('\n');
        const shown = 1 + Math.round((pre.getBoundingClientRect().height - one) / step);
        if (shown <= lines.length) continue;
        const style = getComputedStyle(pre);
        const context = document.createElement('canvas').getContext('2d');
        context.font = `${style.fontSize} ${style.fontFamily}`;
        const width = pre.clientWidth - parseFloat(style.paddingLeft)
            - parseFloat(style.paddingRight);
        found.push({width: Math.round(width), shown: shown, lines: lines.length,
                    wrapping: lines.filter(l => context.measureText(l).width > width)
                                   .map(l => l.slice(0, 90))});
    }
    return found;
}"""
#: Every interactive view, scrolled to its top: its parts (sliders, figure, readout, notes,
#: buttons) that lie outside the visible notebook, and the view's size.
VIEWS_OFF_SCREEN = """() => {
    const scroller = document.querySelector('.jp-NotebookPanel:not(.lm-mod-hidden) .jp-Notebook');
    const views = [...scroller.querySelectorAll('.jp-OutputArea-output')]
        .filter(o => o.querySelector('.widget-slider, .widget-text, .widget-button'));
    return views.map(view => {
        view.scrollIntoView({block: 'start'});
        const visible = scroller.getBoundingClientRect();
        const parts = [...view.querySelectorAll(
            '.widget-slider, .widget-html, .widget-output img, .widget-text, .widget-button,'
            + ' .widget-dropdown, .widget-label')].filter(p => p.offsetParent);
        const outside = parts.filter(p => {
            const r = p.getBoundingClientRect();
            return r.bottom > visible.bottom + 0.5 || r.right > visible.right + 0.5
                || r.top < visible.top - 0.5;
        }).map(p => (p.className.match(/widget-[a-z]+/) || [''])[0] + ': '
                    + (p.innerText || '').slice(0, 40));
        const box = view.getBoundingClientRect();
        return {size: [Math.round(box.width), Math.round(box.height)],
                visible: [Math.round(visible.width), Math.round(visible.height)],
                outside: outside};
    });
}"""
FILE_BROWSER_OPEN = (
    "() => { const f = document.querySelector('#filebrowser'); return !!f && f.offsetWidth > 0; }"
)


def _only_from(page, base: str) -> list[str]:
    """Let ``page`` load only from ``base`` (the network blocked); the list it returns fills with
    what was refused, what failed and every response of 400 or more (a missing file)."""
    problems = []

    def only_base(route):
        if route.request.url.startswith(base):
            route.continue_()
        else:
            problems.append(f"outside: {route.request.url}")
            route.abort()

    page.route("**/*", only_base)
    page.on("requestfailed", lambda r: problems.append(f"failed: {r.url}"))
    page.on("response", lambda r: r.status >= 400 and problems.append(f"{r.status}: {r.url}"))
    return problems


#: The web fonts of the page: those that failed to load, and whether MathJax's TeX font loaded.
FONTS = """() => document.fonts.ready.then(() => {
    const fonts = [...document.fonts];
    return {failed: fonts.filter(f => f.status === 'error').map(f => f.family),
            tex: fonts.some(f => f.family.startsWith('MJXTEX') && f.status === 'loaded')};
})"""


@contextlib.contextmanager
def _notebook(browser, jupyterlab, notebook: str):
    """A page with ``notebook`` (a path in the work folder) open in JupyterLab, its kernel idle,
    the network blocked; closed afterwards. Yields the page and the list of what it could not
    load (see :func:`_only_from`)."""
    base, token = jupyterlab
    page = browser.new_page(viewport=VIEWPORT)
    try:
        problems = _only_from(page, base)
        page.goto(f"{base}/lab/tree/{urllib.parse.quote(notebook)}?reset&token={token}")
        page.wait_for_function(IDLE, timeout=120_000)
        page.wait_for_selector(".jp-MarkdownCell .jp-RenderedMarkdown", timeout=60_000)
        yield page, problems
    finally:
        page.close()


def _run_all(page) -> None:
    """Run > Run All Cells; wait until every cell ran; no cell wrote to stderr or failed."""
    page.locator(".lm-MenuBar-itemLabel", has_text="Run").first.click()
    page.locator(".lm-Menu-itemLabel", has_text="Run All Cells").first.click()
    page.wait_for_function(ALL_RAN, timeout=240_000)
    page.wait_for_function(IDLE, timeout=120_000)
    for kind in ("stderr", "error"):
        bad = page.locator(f'[data-mime-type="application/vnd.jupyter.{kind}"]')
        assert bad.count() == 0, bad.first.inner_text()


def _assert_all_math_rendered(page, expected: int, where: str) -> None:
    """MathJax drew every one of the ``expected`` formulas of the page, and none badly."""
    with contextlib.suppress(Exception):  # the count is asserted below, with the numbers
        page.wait_for_function(
            f"() => document.querySelectorAll('.jp-Notebook mjx-container').length >= {expected}",
            timeout=30_000,
        )
    state = page.evaluate(MATH_STATE, ".jp-NotebookPanel:not(.lm-mod-hidden) .jp-Notebook")
    assert state["bad"] == [], f"{where}: formulas not rendered: {state['bad']}"
    assert state["count"] == expected, f"{where}: {state['count']} formulas drawn, {expected} in it"


def _assert_no_line_wraps(page, where: str) -> None:
    wrapped = page.evaluate(WRAPPED_LINES)
    assert wrapped == [], f"{where}: printed lines wrap: {wrapped}"
    tables = page.evaluate(OVERFLOWING_TABLES)
    assert tables == [], f"{where}: markdown tables wider than their cell: {tables}"


def _assert_views_fit(page, where: str) -> None:
    for view in page.evaluate(VIEWS_OFF_SCREEN):
        assert view["outside"] == [], (
            f"{where}: a view of {view['size']} px does not fit the "
            f"visible {view['visible']} px: {view['outside']}"
        )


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
        " return i && i.getAttribute('src') !== s; }",
        arg=[before],
        timeout=30_000,
    )


def _chinese_term_is_drawn(page, tmp_path) -> None:
    """The Chinese term (in 00: its glossary's cell; in a Chinese notebook: the first paragraph,
    list item or cell that has it) is drawn with CJK glyphs, not missing-glyph boxes."""
    # true when the font is installed, but also for a family the page never declared: the
    # widths below are what prove the glyphs
    assert page.evaluate("() => document.fonts.check('16px \"Noto Sans CJK SC\"')")
    measured = page.evaluate(
        """([term, missing]) => {
        const blocks = [...document.querySelectorAll('.jp-RenderedMarkdown td')];
        const cell = blocks.find(td => td.innerText.trim() === term)
            || [...document.querySelectorAll('.jp-RenderedMarkdown :is(p, li, td)')]
                .find(block => block.innerText.includes(term));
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
    }""",
        [CHINESE_TERM, MISSING_GLYPH],
    )
    assert measured is not None, f"{CHINESE_TERM} not found in the notebook's text"
    term, boxes, em = measured
    assert abs(term - boxes) > 1, f"{CHINESE_TERM} drawn as missing-glyph boxes"
    assert abs(term - len(CHINESE_TERM) * em) < 1  # CJK glyphs are full width: 1 em each


def _gimbal_locks_at_pitch_90(page, tmp_path) -> None:
    """04: pitch to 90 deg changes the readout, redraws, warns of gimbal lock, and still fits."""
    readout = page.locator(".widget-html").first
    figure = page.locator(".widget-output img").first
    before_text, before_img = readout.inner_text(), figure.get_attribute("src")
    _move_slider(page, "pitch", "End")  # to the end of the range: 90 deg
    page.wait_for_function(
        "() => document.querySelector('.widget-html').innerText.includes('Gimbal lock')",
        timeout=30_000,
    )
    assert readout.inner_text() != before_text
    _wait_for_new_figure(page, before_img)
    page.screenshot(path=str(tmp_path / "04-pitch-90.png"))
    slider = page.locator(".widget-slider", has_text="pitch").first.inner_text()
    assert "pitch (deg)" in slider and "90.0" in slider
    for box in (page.locator(".widget-output").first.bounding_box(), figure.bounding_box()):
        assert box["width"] >= MIN_GIMBAL_WIDTH, f"gimbal figure {box['width']} px wide"
    assert "-0.0000" not in readout.inner_text()
    _assert_views_fit(page, "04 at gimbal lock")


def _pose_viewer_redraws(page, tmp_path) -> None:
    """06: moving the yaw slider redraws the pose viewer; at pitch 90 deg its lock note shows,
    and the viewer with the note still fits the screen."""
    before = page.locator(".widget-output img").first.get_attribute("src")
    _move_slider(page, "yaw", "ArrowRight", presses=4)
    _wait_for_new_figure(page, before)
    page.screenshot(path=str(tmp_path / "06-slider-moved.png"))
    _move_slider(page, "pitch", "End")
    page.wait_for_function(
        "() => [...document.querySelectorAll('.widget-html')]"
        ".some(h => h.innerText.includes('gimbal lock'))",
        timeout=30_000,
    )
    _assert_views_fit(page, "06 at gimbal lock")
    page.screenshot(path=str(tmp_path / "06-gimbal-lock.png"))


def _calculator_shows_its_first_result(page, tmp_path) -> None:
    """07, before Run: the calculator's cell shows its first result, not a widget repr."""
    calculator = page.locator(".jp-CodeCell", has_text="calculator_widget()").last
    calculator.scroll_into_view_if_needed()
    shown = calculator.locator(".jp-OutputArea-output").last.inner_text()
    assert "calculator: euler-zyx -30 20 10" in shown and "Box(children=" not in shown


#: What some notebooks show besides the common checks: before Run, and after Run All; the
#: cells of the views whose static form is a picture.
BEFORE_RUN = {
    "00_start_here.ipynb": _chinese_term_is_drawn,
    "07_summary_conversions.ipynb": _calculator_shows_its_first_result,
}
AFTER_RUN = {
    "04_euler_angles_gimbal_lock.ipynb": _gimbal_locks_at_pitch_90,
    "06_practice_numpy.ipynb": _pose_viewer_redraws,
}
VIEW_CELLS = {
    "04_euler_angles_gimbal_lock.ipynb": "gimbal_widget(",
    "06_practice_numpy.ipynb": "pose_viewer(",
}


@pytest.mark.parametrize("notebook", NOTEBOOKS)
def test_notebook_as_a_student_sees_it(browser, jupyterlab, notebook, tmp_path):
    expected = formula_count(course_root() / notebook)
    with _notebook(browser, jupyterlab, notebook) as (page, problems):
        assert page.evaluate(FILE_BROWSER_OPEN), "JupyterLab's default layout: file browser open"
        _assert_all_math_rendered(page, expected, f"{notebook} before Run")
        fonts = page.evaluate(FONTS)
        assert fonts["failed"] == [] and fonts["tex"], f"{notebook}: web fonts {fonts}"
        if notebook in VIEW_CELLS:
            _assert_widget_cell_shows_a_picture(page, VIEW_CELLS[notebook])
        if notebook in BEFORE_RUN:
            BEFORE_RUN[notebook](page, tmp_path)

        _run_all(page)
        _assert_all_math_rendered(page, expected, f"{notebook} after Run All")
        assert page.locator(".jp-CodeCell").count() > 1
        _assert_no_line_wraps(page, f"{notebook} at 1400 px, file browser open")
        _assert_views_fit(page, f"{notebook} at 1400 x 900")
        page.screenshot(path=str(tmp_path / "run-all.png"))
        if notebook in AFTER_RUN:
            AFTER_RUN[notebook](page, tmp_path)

        page.locator(".jp-SideBar.jp-mod-left .lm-TabBar-tab.lm-mod-current").first.click()
        page.set_viewport_size(NARROW)
        page.wait_for_function(
            f"() => !({FILE_BROWSER_OPEN})()"
            " && document.querySelector('.jp-NotebookPanel').offsetWidth"
            f" > {NARROW['width'] - 100}",
            timeout=10_000,
        )
        _assert_no_line_wraps(page, f"{notebook} at 1024 px, file browser closed")
        assert problems == [], f"{notebook}: JupyterLab could not load {problems}"


def test_a_chinese_notebook_as_a_student_sees_it(browser, jupyterlab, tmp_path):
    notebook = f"{CHINESE_FOLDER}/{CHINESE_NOTEBOOK}"
    expected = formula_count(course_root() / "zh" / CHINESE_NOTEBOOK)
    with _notebook(browser, jupyterlab, notebook) as (page, problems):
        _assert_all_math_rendered(page, expected, f"{notebook} before Run")
        _chinese_term_is_drawn(page, tmp_path)
        _run_all(page)
        _assert_all_math_rendered(page, expected, f"{notebook} after Run All")
        _assert_no_line_wraps(page, f"{notebook} at 1400 px, file browser open")
        line = _wrong_answer_gets_a_check_line(page)
        assert line.startswith("\u2718 练习 01.1：还不对 - "), line  # the check speaks Chinese
        page.screenshot(path=str(tmp_path / "zh-wrong-answer.png"))
        assert problems == [], f"{notebook}: JupyterLab could not load {problems}"


def _wrong_answer_gets_a_check_line(page) -> str:
    """Type :data:`WRONG_ANSWER` into the first exercise's answer cell, run it and its check
    cell (Shift+Enter twice, as a student does); return the check's line, which must say "not
    yet right" (its mark: the status is the same in every language) and name the exercise."""
    answer = page.locator(".jp-CodeCell", has_text="def body_to_world_2d").first
    answer.scroll_into_view_if_needed()
    answer.locator(".cm-content").click()
    page.keyboard.press("ControlOrMeta+a")
    page.keyboard.insert_text(WRONG_ANSWER)  # as typed, without the editor's auto-indent
    page.keyboard.press("Shift+Enter")  # runs it; the check cell is next
    page.keyboard.press("Shift+Enter")
    check = page.locator(".jp-CodeCell", has_text='check("01.1"').first
    wrong = check.locator(".slamcourse-feedback.slamcourse-wrong")
    wrong.wait_for(timeout=60_000)
    line = wrong.inner_text()
    assert line.startswith("\u2718 ") and "01.1" in line, line
    return line


class _QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


@pytest.fixture(scope="module")
def site(tmp_path_factory):
    """``slamcourse site`` of the student notebooks, served on 127.0.0.1: its base URL."""
    from slamcourse.course.site import build_site

    folder = tmp_path_factory.mktemp("site")
    build_site(folder)
    handler = functools.partial(_QuietHandler, directory=str(folder))
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    try:
        yield f"http://127.0.0.1:{server.server_address[1]}/"
    finally:
        server.shutdown()
        server.server_close()


@contextlib.contextmanager
def _site_page(browser, base: str, viewport: dict):
    """A page that may load only the site: [what failed, was refused or was missing]."""
    page = browser.new_page(viewport=viewport)
    try:
        yield page, _only_from(page, base)
    finally:
        page.close()


#: The site's languages: the folder of their pages in the site, and of their notebooks.
SITE_LANGUAGES = {"": course_root(), "zh/": course_root() / "zh"}


def test_every_site_page_renders_its_math_offline(browser, site):
    with _site_page(browser, site, VIEWPORT) as (page, problems):
        for (folder, notebooks), notebook in (
            (lang, nb) for lang in SITE_LANGUAGES.items() for nb in NOTEBOOKS
        ):
            name = folder + notebook.removesuffix(".ipynb")
            page.goto(f"{site}{name}.html")
            page.wait_for_function(
                "() => window.MathJax && MathJax.startup && MathJax.startup.promise", timeout=30_000
            )
            page.evaluate("() => MathJax.startup.promise")
            fonts = page.evaluate(FONTS)
            state = page.evaluate(MATH_STATE, "main")
            assert state["bad"] == [], f"{name}: formulas not rendered: {state['bad']}"
            expected = formula_count(notebooks / notebook)
            assert state["count"] == expected, f"{name}: {state['count']} of {expected} formulas"
            assert fonts["failed"] == [] and fonts["tex"], f"{name}: web fonts {fonts}"
            assert page.locator('header a[href="index.html"]').count() >= 1, name
            assert problems == [], f"{name}: {problems}"
        page.goto(site + "04_euler_angles_gimbal_lock.html")
        gimbal = page.locator(".jp-CodeCell", has_text="gimbal_widget(").last
        assert gimbal.locator(".jp-OutputArea-output img").count() >= 1
        for folder in SITE_LANGUAGES:
            page.goto(f"{site}{folder}index.html")
            links = page.locator("main li a")
            assert [links.nth(i).get_attribute("href") for i in range(links.count())] == [
                n.replace(".ipynb", ".html") for n in NOTEBOOKS
            ]
        page.locator("header a.sc-lang").click()  # from the Chinese index to the English
        page.wait_for_url(f"{site}index.html")
        assert problems == []


#: Wider than the screen: the page, and each element that sticks out on the right.
TOO_WIDE = """() => {
    const width = document.documentElement.clientWidth;
    const out = [...document.querySelectorAll('main *, header *')].filter(e => {
        const r = e.getBoundingClientRect();
        return r.width > 0 && r.right > width + 1 && !e.closest('[style*="overflow"], pre,'
            + ' .jp-OutputArea-output, mjx-container, table');
    }).map(e => e.tagName + '.' + e.className + ': ' + (e.innerText || '').slice(0, 40));
    return {page: document.documentElement.scrollWidth - width, out: out.slice(0, 5),
            font: parseFloat(getComputedStyle(document.querySelector('main p, main li'))
                             .fontSize)};
}"""


@pytest.mark.parametrize("name", ["index", "05_quaternions", "zh/index", "zh/05_quaternions"])
def test_site_is_readable_on_a_phone(browser, site, name, tmp_path):
    with _site_page(browser, site, PHONE) as (page, problems):
        page.goto(f"{site}{name}.html")
        page.evaluate("() => document.fonts.ready")
        if not name.endswith("index"):
            page.evaluate("() => MathJax.startup.promise")
        page.screenshot(path=str(tmp_path / f"{name.replace('/', '-')}-phone.png"))
        wide = page.evaluate(TOO_WIDE)
        assert wide["page"] <= 0 and wide["out"] == [], f"{name}: wider than a phone: {wide}"
        assert wide["font"] >= 14, f"{name}: text of {wide['font']} px"
        assert page.locator('header a[href="index.html"]').first.is_visible()
        assert problems == []
