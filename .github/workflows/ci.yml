# The README's two commands on Linux, for the oldest and newest supported Python, plus a weekly
# drift check that installs the newest releases instead of the pins.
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
    runs-on: ubuntu-latest
    strategy:
      fail-fast: false
      matrix:
        python: ["3.11", "3.13"]
    steps:
      - uses: actions/checkout@v4
      - uses: actions/setup-python@v5
        with:
          python-version: ${{ matrix.python }}
      - name: Chromium for the browser test
        run: sudo apt-get update && sudo apt-get install -y chromium || sudo apt-get install -y chromium-browser
      - name: Install (README command 1, without opening JupyterLab)
        run: |
          python -m pip install -r environment.txt
          python -m pip install -r requirements-browser.txt
      - name: Lint
        run: ruff check .
      - name: Test (README command 2)
        run: python -m pytest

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
            hypothesis scipy mpmath ruff nbclient nbformat nbconvert ipykernel
          python -m pip install -e . --no-deps
      - name: Unit tests and notebooks (lax output comparison)
        run: python -m pytest -p no:cacheprovider --override-ini="addopts=" --nbval-lax --nbval-current-env tests notebooks -m "not browser"
