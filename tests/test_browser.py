"""End to end: the course as a student meets it, in JupyterLab in a real (headless) browser.

Starts JupyterLab on 127.0.0.1 with a random free port and a token, serving a student work folder
made by ``slamcourse start``; opens the gimbal notebook in Debian's Chromium driven by Playwright,
runs all cells, and checks what the student would see: no error output, math rendered by MathJax
(in markdown and in sympy output), figures shown as images, and gimbal sliders that change the
readout and redraw the figure. Runs with ``python -m pytest -m browser``, and in the plain suite
whenever Chromium and Playwright are installed (``.ci/run`` installs them).
"""

import json
import os
import secrets
import signal
import socket
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

import pytest

from slamcourse.course.start import start

CHROMIUM = Path("/usr/bin/chromium")
NOTEBOOK = "04_euler_angles_gimbal_lock.ipynb"
CHROMIUM_FLAGS = ["--no-sandbox", "--disable-gpu", "--disable-background-networking",
                  "--disable-component-update", "--disable-sync", "--no-first-run"]
LAB_SETTINGS = {  # private user settings: no news prompt, every cell rendered in the DOM
    "@jupyterlab/apputils-extension/notification.jupyterlab-settings":
        {"fetchNews": "false", "checkForUpdates": False},
    "@jupyterlab/notebook-extension/tracker.jupyterlab-settings": {"windowingMode": "none"},
}


def _missing() -> str | None:
    """Why the browser test cannot run here, or None."""
    if not CHROMIUM.is_file():
        return f"Debian's chromium is not installed ({CHROMIUM} missing)"
    try:
        import playwright.sync_api  # noqa: F401
    except ImportError:
        return "playwright for Python is not installed (pip install playwright)"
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


@pytest.fixture
def jupyterlab(tmp_path):
    """A JupyterLab server of its own on a student work folder; stopped whatever happens."""
    work = tmp_path / "work"
    start(work)
    settings = tmp_path / "lab-settings"
    for name, values in LAB_SETTINGS.items():
        path = settings / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(json.dumps(values))
    env = dict(os.environ, JUPYTERLAB_SETTINGS_DIR=str(settings),
               JUPYTERLAB_WORKSPACES_DIR=str(tmp_path / "workspaces"),
               JUPYTER_CONFIG_DIR=str(tmp_path / "config"),
               JUPYTER_RUNTIME_DIR=str(tmp_path / "runtime"), IPYTHONDIR=str(tmp_path / "ipython"))
    port, token = _free_port(), secrets.token_hex(16)
    command = [sys.executable, "-m", "jupyter", "lab", "--no-browser", "--ServerApp.ip=127.0.0.1",
               f"--ServerApp.port={port}", "--ServerApp.port_retries=0",
               f"--IdentityProvider.token={token}", f"--ServerApp.root_dir={work}"]
    if os.geteuid() == 0:
        command.append("--allow-root")
    log = tmp_path / "jupyterlab.log"
    with open(log, "w") as out:
        proc = subprocess.Popen(command, stdout=out, stderr=subprocess.STDOUT, env=env,
                                start_new_session=True)
    try:
        base = f"http://127.0.0.1:{port}"
        _wait_until_up(f"{base}/api/status?token={token}", proc, log)
        yield base, token
    finally:
        os.killpg(proc.pid, signal.SIGTERM)
        try:
            proc.wait(timeout=20)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()


def _count(page, selector: str) -> int:
    return page.locator(selector).count()


def test_gimbal_notebook_in_jupyterlab(jupyterlab, tmp_path):
    from playwright.sync_api import sync_playwright

    base, token = jupyterlab
    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=str(CHROMIUM), args=CHROMIUM_FLAGS)
        try:
            page = browser.new_page(viewport={"width": 1400, "height": 1000})
            page.goto(f"{base}/lab/tree/{NOTEBOOK}?token={token}")
            idle = ("() => (document.querySelector('#jp-main-statusbar') || {innerText: ''})"
                    ".innerText.includes('Idle')")
            page.wait_for_function(idle, timeout=120_000)
            page.locator(".lm-MenuBar-itemLabel", has_text="Run").first.click()
            page.locator(".lm-Menu-itemLabel", has_text="Run All Cells").first.click()
            all_ran = """() => {
                const prompts = [...document.querySelectorAll('.jp-CodeCell .jp-InputPrompt')];
                return prompts.length > 0 && prompts.every(p => /\\[\\d+\\]/.test(p.innerText));
            }"""
            page.wait_for_function(all_ran, timeout=240_000)
            page.wait_for_function(idle, timeout=120_000)
            page.screenshot(path=str(tmp_path / "run-all.png"))

            assert _count(page, ".jp-CodeCell") > 5
            stderr = page.locator('[data-mime-type="application/vnd.jupyter.stderr"]')
            assert stderr.count() == 0, stderr.first.inner_text()
            assert _count(page, ".jp-MarkdownCell mjx-container") > 0, "markdown math not rendered"
            assert _count(page, ".jp-OutputArea-output mjx-container") > 0, "sympy not rendered"
            assert _count(page, ".jp-OutputArea-output img") > 0, "no figure shown"

            slider = page.locator(".widget-slider", has_text="pitch").first
            slider.scroll_into_view_if_needed()
            readout = page.locator(".widget-html").first
            figure = page.locator(".widget-output img").first
            before_text, before_img = readout.inner_text(), figure.get_attribute("src")
            slider.locator(".noUi-handle").first.focus()
            for _ in range(5):
                page.keyboard.press("ArrowRight")
            page.wait_for_function(
                "([t]) => document.querySelector('.widget-html').innerText !== t",
                arg=[before_text], timeout=30_000)
            page.wait_for_function(
                "([s]) => { const i = document.querySelector('.widget-output img');"
                " return i && i.getAttribute('src') !== s; }", arg=[before_img], timeout=30_000)
            page.screenshot(path=str(tmp_path / "slider-moved.png"))
        finally:
            browser.close()
