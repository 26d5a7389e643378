# The README's two commands on Linux, Windows and macOS, for the oldest and newest supported
# Python, plus a weekly drift check that installs the newest releases instead of the pins.
# On Linux the suite runs a second time with numpy held to its SIMD baseline, as .ci/run does:
# GitHub's runners mix Intel and AMD CPUs, and no stored output may depend on which one ran.
name: ci

on:
  push:
  pull_request:
  schedule:
    - cron: "17 4 * * 1"   # Mondays 04:17 UTC: the drift check
  workflow_dispatch:

jobs:
  test:
    if: github.event_name != 'schedule'
    runs-on: ${{ matrix.os }}
    strategy:
      fail-fast: false
      matrix:
        os: [ubuntu-latest, windows-latest, macos-latest]
        python: ["3.11", "3.13"]
    defaults:
      run:
        shell: bash   # Git Bash on Windows: the same commands everywhere
    steps:
      - uses: actions/checkout@v4
      - uses: actions/setup-python@v5
        with:
          python-version: ${{ matrix.python }}
      - name: Install (README command 1, without opening JupyterLab)
        run: |
          python -m pip install -r environment.txt
          python -m pip install -r requirements-browser.txt
      - name: A browser for the browser test (Playwright's own Chromium), a CJK font, bubblewrap
        run: |
          if [ "$RUNNER_OS" = "Linux" ]; then
            python -m playwright install --with-deps chromium
            sudo apt-get install -y fonts-noto-cjk bubblewrap
            # The grader's sandbox (bubblewrap) needs unprivileged user namespaces, which
            # Ubuntu 24.04's AppArmor restricts by default.
            sudo sysctl -w kernel.apparmor_restrict_unprivileged_userns=0
          else
            python -m playwright install chromium
          fi
      - name: Lint, format and types (as .ci/run)
        run: |
          ruff check .
          ruff format --check .
          mypy
      - name: Test (README command 2); a skipped test fails the job
        run: |
          python -m pytest -p no:cacheprovider | tee pytest.log
          status=${PIPESTATUS[0]}
          if grep -q "SKIPPED" pytest.log; then echo "a test was skipped" >&2; exit 1; fi
          exit "$status"
      - name: Test again with numpy held to its SIMD baseline (x86-64 Linux)
        if: runner.os == 'Linux'
        env:
          NPY_DISABLE_CPU_FEATURES: "X86_V3 X86_V4 AVX512_ICL AVX512_SPR"
        run: |
          python -c "import numpy; numpy.show_runtime()"
          # the tests marked `once` (course tools, browser) ran in the step before
          python -m pytest -p no:cacheprovider -m "not once" | tee pytest-baseline.log
          status=${PIPESTATUS[0]}
          if grep -q "SKIPPED" pytest-baseline.log; then echo "a test was skipped" >&2; exit 1; fi
          exit "$status"

  drift:
    if: github.event_name == 'schedule' || github.event_name == 'workflow_dispatch'
    runs-on: ubuntu-latest
    steps:
      - uses: actions/checkout@v4
      - uses: actions/setup-python@v5
        with:
          python-version: "3.13"
      - name: Install the newest releases instead of the pins
        run: |
          python -m pip install jupyterlab numpy matplotlib sympy nbval ipywidgets pytest \
            pytest-xdist hypothesis scipy mpmath threadpoolctl ruff nbclient nbformat nbconvert \
            ipykernel django-static-mathjax polib build
          python -m pip install -e . --no-deps
      - name: Unit tests and notebooks (lax output comparison)
        run: python -m pytest -p no:cacheprovider --override-ini="addopts=" -n auto --dist loadfile --nbval-lax --nbval-current-env tests notebooks -m "not browser"
