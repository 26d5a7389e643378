"""The views' words in the notebook's language: the labels and readouts of the gimbal view, the
pose viewer, the calculator and their sliders, and the texts the figure helpers of
:mod:`slamcourse.viz.plot` draw themselves (the labels of ``plot_orientation_paths``).

Every text of a view is written in English in the code and shown through :func:`translated`,
which looks it up in :data:`WORDS` for the current :func:`language`; the English text is the key,
and a text with values is a ``str.format`` template (``"yaw {:.1f}°"``) whose translation keeps
the same fields. A language without a table here, or a text missing from its table, shows the
English.

The language is set like the exercise checks': ``language("zh")`` in the kernel, which a
Chinese notebook's first cell does (``setup(lang="zh")``,
:func:`slamcourse.course.notebook.setup`); failing that, the environment variable the checks
read too, ``SLAMCOURSE_LANG`` (``zh``; ``zh_CN.UTF-8`` and ``zh-Hans`` mean ``zh`` too), read at
every call; else English. The views do not import :mod:`slamcourse.exercises`, nor the checks
the views. Texts that come from the core library (the calculator's notes, its refusals) stay
English, as its ``ValueError`` messages do: they are the library's API.
"""

from __future__ import annotations

import os
import re

#: The environment variable of the notebook's language (shared with the exercise checks).
LANGUAGE_VARIABLE = "SLAMCOURSE_LANG"

#: English -> translation, per language.
WORDS: dict[str, dict[str, str]] = {
    "zh": {
        # sliders (their names and units) and the Euler angles' names
        "yaw": "偏航",
        "pitch": "俯仰",
        "roll": "滚转",
        "deg": "度",
        "m": "米",
        # figure titles of the gimbal view and the pose viewer
        "yaw {:.1f}°, pitch {:.1f}°, roll {:.1f}°": "偏航 {:.1f}°，俯仰 {:.1f}°，滚转 {:.1f}°",
        # the gimbal view's readout
        "R = Rz(yaw) Ry(pitch) Rx(roll)": "R = Rz(偏航) Ry(俯仰) Rx(滚转)",
        "rank of the Jacobian d(R)/d(yaw, pitch, roll)": "雅可比矩阵 d(R)/d(偏航, 俯仰, 滚转) 的秩",
        "smallest singular value": "最小奇异值",
        "yaw - roll": "偏航 - 滚转",
        "yaw + roll": "偏航 + 滚转",
        "<b>&#9888; Gimbal lock</b>: pitch is {:.2f}&deg; from {:+d}&deg;. The roll axis lies "
        "(almost) on the yaw axis: the matrix depends (almost) only on {}, and one degree of "
        "freedom is lost.": "<b>&#9888; 万向锁</b>：俯仰角离 {1:+d}&deg; 只有 {0:.2f}&deg;。"
        "滚转轴（几乎）落在偏航轴上：矩阵（几乎）只取决于 {2}，失去了一个自由度。",
        # the pose viewer's readout
        "quaternion [w, x, y, z]": "四元数 [w, x, y, z]",
        "[x, y, z, w] (Eigen coeffs(), SciPy, TUM)": "[x, y, z, w]（Eigen coeffs()、SciPy、TUM）",
        "rotation vector θn": "旋转向量 θn",
        "axis n, angle θ": "转轴 n，转角 θ",
        "Euler Z-Y-X read back from R": "由 R 读回的 Z-Y-X 欧拉角",
        "yaw {:.2f}&deg;, pitch {:.2f}&deg;, roll {:.2f}&deg;": "偏航 {:.2f}&deg;，俯仰 {:.2f}&deg;，滚转 {:.2f}&deg;",
        # the texts that plot_orientation_paths draws itself (slamcourse.viz.plot)
        "start": "起点",
        "end": "终点",
        "angle turned per step of t = {:.2g} [degrees]": "t 每步（步长 {:.2g}）转过的角度 [度]",
        "angular speed": "角速度",
        # the calculator
        "form": "形式",
        "numbers": "数值",
        "angles in degrees": "角度用度",
        "input": "输入",
        "rotation matrix R": "旋转矩阵 R",
        "rotation vector (rad)": "旋转向量（弧度）",
        "axis, angle": "转轴，转角",
        "{}, {} deg": "{}，{} 度",
        "Euler Z-Y-X (deg)": "Z-Y-X 欧拉角（度）",
        "quaternion [x, y, z, w]": "四元数 [x, y, z, w]",
        "slamcourse, Eigen's Quaterniond(w, x, y, z)": "slamcourse，Eigen 的 Quaterniond(w, x, y, z)",
        "Eigen's coeffs(), SciPy, ROS, TUM": "Eigen 的 coeffs()、SciPy、ROS、TUM",
        "note": "说明",
        "refused: {}": "拒绝：{}",
        "calculator: {} ({})": "计算器：{}（{}）",
        "degrees": "度",
        "radians": "弧度",
    },
}


#: ``language(lang)`` in this kernel: ``None`` until called, then it overrides the variable.
_override: list[str | None] = [None]


def _code(name: str) -> str:
    """``zh`` for ``zh``, ``zh_CN.UTF-8``, ``zh-Hans``, ``ZH``."""
    return re.split(r"[-_.@]", name.strip().lower(), maxsplit=1)[0]


def language(lang: str | None = None) -> str:
    """The views' language; ``language("zh")`` sets it first for this kernel.

    Parameters
    ----------
    lang : str, optional
        A language code (``"zh"``, ``"en"``; ``"zh_CN"`` counts as ``"zh"``). Set, it overrides
        ``SLAMCOURSE_LANG``.

    Returns
    -------
    str
        The language set, else ``SLAMCOURSE_LANG``'s, else ``"en"``; a language without a table
        in :data:`WORDS` counts as English.
    """
    if lang is not None:
        _override[0] = _code(str(lang))
    code = (
        _override[0] if _override[0] is not None else _code(os.environ.get(LANGUAGE_VARIABLE, ""))
    )
    return code if code in WORDS else "en"


def reset_language() -> None:
    """A fresh kernel's state: the language as ``SLAMCOURSE_LANG`` says."""
    _override[0] = None


def translated(text: str) -> str:
    """``text`` (English, a label or a ``str.format`` template) in the views' :func:`language`;
    the English itself where there is no translation."""
    return WORDS.get(language(), {}).get(text, text)
