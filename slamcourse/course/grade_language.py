"""The language of what ``python -m slamcourse grade`` writes for people: ``--lang en|zh``.

``report.html``, the feedback pages and the summary line are written with :func:`words`: a
function ``tr(template, **fields)`` that gives an English template (``"{correct} of {total}
correct"``) in the report's language, formatted. The Chinese of every template is :data:`ZH`,
a dictionary in this module rather than a gettext catalogue: the grader is a teacher's tool
with about a hundred short phrases, a ``.py`` module ships in the wheel without a
``package-data`` rule, and ``tests/course/test_grade_zh.py`` holds it in step with the code
(every ``tr("...")`` and ``Said("...")`` of ``slamcourse/course/grade*.py``, every status and
exercise kind has its Chinese with the same ``{fields}``, and no entry is left that the code no
longer uses: a changed English template is a missing one).

What is data stays English in every language: the columns and values of the CSV files
(``status`` is ``correct``, ``wrong``, ...; a mistake's name is its English name; a grade's
``detail``). The check lines quoted in the pages are the checks' own, in the language of the
notebooks graded. The grader's own explanations (why there is no verdict: a timeout, an error,
a missing check cell, a tampering) are :class:`Said` texts: the English of ``grades.csv`` that
keeps its template and fields, so that the pages show it in their language (:func:`in_language`).
"""

from __future__ import annotations

from collections.abc import Callable

#: The languages of the report.
LANGUAGES = ("en", "zh")

#: The Chinese of each English template (terms as in the Chinese notebooks: 练习, 提示,
#: 常见错误, 检查; full-width punctuation after Chinese words).
ZH: dict[str, str] = {
    # the statuses of grades.csv, and the exercises' kinds (as in the notebooks' headings)
    "correct": "正确",
    "wrong": "答错",
    "not attempted": "未作答",
    "error": "出错",
    "timeout": "超时",
    "tampered": "篡改",
    "unreadable": "无法读取",
    "implement": "实现",
    "compute": "计算",
    "derive": "推导",
    "predict": "预测",
    # report.html
    "Grades": "成绩",
    "Grades of the class": "全班成绩",
    "{submissions} submissions, {notebooks} notebooks, graded {when} UTC. Each submission "
    "counts once per exercise (its best copy).": "共 {submissions} 份提交、{notebooks} 个笔记本，评分时间 {when} UTC。每份提交在每道练习上"
    "只计一次（取其最好的一份）。",
    "Sandbox: {sandbox}.": "沙箱：{sandbox}。",
    "Per exercise": "按练习",
    "exercise": "练习",
    "most frequent mistake": "最常见的错误",
    "hints asked for": "查看提示次数",
    "{name} ({count})": "{name}（{count}）",
    "Exercise {exercise}": "练习 {exercise}",
    "Exercise {exercise} ({kind}): {task}": "练习 {exercise}（{kind}）：{task}",
    "statuses and mistakes of exercise {exercise}": "练习 {exercise} 的结果与常见错误",
    "Notebooks without exercises": "没有练习的笔记本",
    "submission": "提交",
    "notebook": "笔记本",
    "why": "原因",
    "Per student": "按学生",
    "{submission}: {correct} of {total} correct": "{submission}：{total} 道练习中 {correct} 道正确",
    "{correct} of {total} correct": "{total} 道练习中 {correct} 道正确",
    "status": "结果",
    "mistake": "常见错误",
    "detail": "检查的说明",
    "hints": "提示次数",
    # the figure of an exercise
    "submissions": "提交数",
    "Exercise {exercise}: status": "练习 {exercise}：结果",
    "no catalogued mistake": "没有已收录的常见错误",
    "most frequent mistakes": "最常见的错误",
    # the class at a glance
    "The class at a glance": "全班一览",
    "(a superscript: hints asked for). Students from the lowest score up, exercises from the "
    "lowest share correct up; each student's best copy.": "（上标：查看提示的次数）。学生按得分从低到高排列，练习按正确率从低到高排列；"
    "每名学生取其最好的一份。",
    "student": "学生",
    "score": "得分",
    "{exercise}: {rate} of the class correct": "{exercise}：全班 {rate} 正确",
    "correct in the class": "全班正确率",
    "no notebook with this exercise": "没有含这道练习的笔记本",
    "{exercise}: {status}": "{exercise}：{status}",
    "{said} - {mistake}": "{said} - {mistake}",
    "{said}; 1 hint": "{said}；查看提示 1 次",
    "{said}; {hints} hints": "{said}；查看提示 {hints} 次",
    # the feedback pages
    "Feedback: {submission}": "反馈：{submission}",
    "Feedback for {submission}": "{submission} 的反馈",
    "Not graded: {reason}": "未评分：{reason}",
    "Score: {score} of {out_of} points ({percent}%).": "得分：{score} 分（满分 {out_of} 分，{percent}%）。",
    "what the check says": "检查的说明",
    # the summary line of the command
    "{notebooks} notebooks of {submissions} submissions ({graded} with exercises): {correct} "
    "of {total} exercises correct. Wrote {files}. Sandbox: {sandbox}.": "共 {submissions} 份提交、{notebooks} 个笔记本（{graded} 个含练习）：{total} 道练习中 "
    "{correct} 道正确。已写入 {files}。沙箱：{sandbox}。",
    "{files} and {last}": "{files} 和 {last}",
    ", ": "、",
    # what the kernels ran in (the summary line and the report)
    "each kernel ran in a bubblewrap sandbox (no network, files read-only but the notebook's "
    "copy, private /tmp and home, no view of other processes; at most {memory} GiB of memory "
    "per process, {processes} processes, {cpu} s of CPU)": "每个内核都在 bubblewrap 沙箱中运行（不能联网；除笔记本的副本外文件只读；/tmp 和"
    "主目录独立；看不到其他进程；每个进程最多 {memory} GiB 内存、{processes} 个进程、"
    "{cpu} 秒 CPU 时间）",
    "no sandbox (--sandbox off): the kernels ran as you, on your machine": "没有沙箱（--sandbox off）：内核以你的身份在你的机器上运行",
    "no sandbox ({why}): the kernels ran as you, on your machine": "没有沙箱（{why}）：内核以你的身份在你的机器上运行",
    "--sandbox on, but {why}": "指定了 --sandbox on，但{why}",
    "bubblewrap needs Linux, this is {platform}": "bubblewrap 需要 Linux，这里是 {platform}",
    "bwrap was not found (install the package bubblewrap)": "找不到 bwrap（请安装 bubblewrap 软件包）",
    "bwrap could not run: {error}": "bwrap 无法运行：{error}",
    "bwrap could not run here (exit {code}: {said})": "bwrap 无法在这里运行（退出码 {code}：{said}）",
    # the grader's explanations of a grade (Said texts: grade_verdict, grade_notebook, grade)
    "code cell {cell}": "第 {cell} 个代码单元格",
    "the grader's check of an answer": "评分程序对答案的检查",
    "the notebook did not finish within {timeout:g} s ({cell} was running)": "笔记本没有在 {timeout:g} 秒内运行完（当时正在运行{cell}）",
    "the kernel died in {cell} (os._exit, a crash, or out of memory)": "内核在{cell}中终止（os._exit、崩溃或内存不足）",
    "the grader could not run the notebook: {error}": "评分程序无法运行这个笔记本：{error}",
    "{detail}; code cell {cell} raised {error}": "{detail}；第 {cell} 个代码单元格抛出了 {error}",
    'the notebook printed "{claimed}" but the grader\'s check says: {detail}': "笔记本打印了“{claimed}”，但评分程序的检查结果是：{detail}",
    "{detail} [graded `{graded}`, the answer of the course's check cell; the notebook's check "
    "cell passes `{own}`, which gives: {other}]": "{detail}［评分的是课程检查单元格的答案 `{graded}`；笔记本自己的"
    "检查单元格传入的是 `{own}`，其结果为：{other}］",
    'no check("{exercise}", ...) cell, and the course\'s notebooks give no answer name for it': '没有 check("{exercise}", ...) 单元格，课程的笔记本中也找不到它的答案名',
    "the grader's first cell failed: {error}": "评分程序的第一个单元格出错：{error}",
    "no result": "没有结果",
    "the grader's cell raised {error}": "评分程序的单元格抛出了 {error}",
    "{detail} [the notebook has no check cell for it: graded at its end]": "{detail}［笔记本中没有它的检查单元格：在笔记本末尾评分］",
    "the grader could not grade it: {error}": "评分程序无法为它评分：{error}",
    "not a readable notebook: {error}": "不是可读取的笔记本：{error}",
    "the notebook changed the course's files: {files}": "笔记本改动了课程的文件：{files}",
    'no exercises of this course: no check("NN.k", ...) call of a known exercise, and the name '
    "does not start with a notebook number that has exercises": '没有本课程的练习：既没有对已知练习的 check("NN.k", ...) 调用，'
    "文件名也不是以含练习的笔记本编号开头",
    # what the grader's first cell finds in the kernel (slamcourse.course.grade_inside)
    "`{expression}` could not be evaluated: {error}": "无法求值 `{expression}`：{error}",
    "the grader's first cell did not run": "评分程序的第一个单元格没有运行",
    "{name} was imported from {file}, not from the course": "{name} 是从 {file} 导入的，不是来自课程",
    "the notebook's `check` is not slamcourse.exercises.check: it was redefined": "笔记本中的 `check` 不是 slamcourse.exercises.check：它被重新定义了",
    "the notebook replaced {names}": "笔记本替换了 {names}",
    "{names} and {more} more": "{names} 等（另有 {more} 个）",
    "{problems}": "{problems}",
    "; ": "；",
}

#: The dictionary of each language but English.
DICTIONARIES = {"zh": ZH}


def words(lang: str) -> Callable[..., str]:
    """``tr(template, **fields)``: the English ``template`` in ``lang``, formatted.

    Parameters
    ----------
    lang : {"en", "zh"}
        The report's language.

    Returns
    -------
    callable
        ``tr("{a} of {b}", a=1, b=2)`` is ``template.format(a=1, b=2)`` with the template of
        ``lang`` (the English one where ``lang`` has none).

    Raises
    ------
    ValueError
        If ``lang`` is not one of :data:`LANGUAGES`.
    """
    if lang not in LANGUAGES:
        raise ValueError(f"report language {lang!r}: expected one of {', '.join(LANGUAGES)}")
    dictionary = DICTIONARIES.get(lang, {})

    def tr(template: str, /, **fields) -> str:
        return dictionary.get(template, template).format(**fields)

    return tr


#: The English report's ``tr`` (the default of the functions that write).
ENGLISH = words("en")


class Said(str):
    """A text of the grader for people, as English (``str``: what ``grades.csv`` stores) that
    keeps its ``template`` and ``fields``, so that a report can write it in its language.

    A field may itself be a :class:`Said` text or a list of them (joined with ``"; "``, in
    Chinese ``"；"``); any other value is formatted by the template (``{timeout:g}``).

    Examples
    --------
    >>> cell = Said("code cell {cell}", cell=3)
    >>> said = Said("the kernel died in {cell} (os._exit, a crash, or out of memory)", cell=cell)
    >>> print(said)
    the kernel died in code cell 3 (os._exit, a crash, or out of memory)
    >>> print(in_language(said, words("zh")))
    内核在第 3 个代码单元格中终止（os._exit、崩溃或内存不足）
    """

    template: str
    fields: dict

    def __new__(cls, template: str, /, **fields) -> Said:
        self = super().__new__(cls, _render(template, fields, ENGLISH))
        self.template, self.fields = template, fields
        return self

    def __reduce__(self):  # a grade crosses processes (grade --jobs)
        return (_said, (self.template, self.fields))

    def to_json(self) -> dict:
        """The text as JSON (``{"template": ..., "fields": {...}}``), for :func:`from_json`."""
        return {"template": self.template, "fields": _json_fields(self.fields)}


def _said(template: str, fields: dict) -> Said:
    return Said(template, **fields)


def _json_fields(fields: dict) -> dict:
    def one(value):
        if isinstance(value, Said):
            return value.to_json()
        return [one(v) for v in value] if isinstance(value, list) else value

    return {name: one(value) for name, value in fields.items()}


def from_json(value):
    """The :class:`Said` text of :meth:`Said.to_json`'s JSON (a list of them for a list, any
    other value itself): how the kernel's texts (``grade_inside``) come back."""
    if isinstance(value, dict) and set(value) == {"template", "fields"}:
        return Said(value["template"], **{k: from_json(v) for k, v in value["fields"].items()})
    return [from_json(v) for v in value] if isinstance(value, list) else value


def _render(template: str, fields: dict, tr: Callable[..., str]) -> str:
    def one(value):
        if isinstance(value, Said):
            return _render(value.template, value.fields, tr)
        return tr("; ").join(map(one, value)) if isinstance(value, list) else value

    return tr(template, **{name: one(value) for name, value in fields.items()})


def in_language(text: str, tr: Callable[..., str]) -> str:
    """``text`` in the language of ``tr``: a :class:`Said` text translated, any other text (a
    check's line, already in its notebook's language; data) as it is."""
    return _render(text.template, text.fields, tr) if isinstance(text, Said) else text
