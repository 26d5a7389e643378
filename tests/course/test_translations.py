"""The translation pipeline: units, catalogue update (new, fuzzy, obsolete), translated notebooks
whose code and ids are the English ones, and what ``build --check`` says about a catalogue."""

import ast
import io
import tokenize

import nbformat
import pytest

from slamcourse.course import build, files, start, translate

MARKDOWN = (
    "# Rotations\n\nA rotation matrix is orthogonal.\nIts determinant is +1.\n\n"
    "$$R^T R = I$$\n\n```python\nx = 1  # not a unit\n```\n\n- one\n- two"
)
CODE = (
    "import numpy as np\n\n"
    "# the angle, in radians\n"
    "theta = 0.5  # half a radian\n"
    'label = "not a label"\n'
    'print("angle:", theta)\n'
    'print(f"cos(theta) = {np.cos(theta):.3f}")\n'
    'ax.set_title("A rotation")  # noqa: F821\n'
    'ax.plot([0, 1], [0, 1], label="x axis")  # noqa: F821\n'
    'print("x")\n'
    'styles = [("tab:red", "the textbook vector"), ("tab:blue", "slamcourse")]\n'
    'names = {"matrix": "rotation matrix"}\n'
)
ZH = {
    "# Rotations": "# 旋转",
    "A rotation matrix is orthogonal.\nIts determinant is +1.": "旋转矩阵是正交矩阵，\n行列式为 +1。",
    "- one\n- two": "- 一\n- 二",
    "the angle, in radians": "角度，单位为弧度",
    "half a radian": "半个弧度",
    '"angle:"': '"角度:"',
    'f"cos(theta) = {np.cos(theta):.3f}"': 'f"cos(θ) 为 {np.cos(theta):.3f}"',
    '"A rotation"': '"一次旋转"',
    '"x axis"': '"x 轴"',
    '"the textbook vector"': '"教科书的向量"',
    '"slamcourse"': '"slamcourse"',
    '"rotation matrix"': '"旋转矩阵"',
}


def _english():
    nb = nbformat.v4.new_notebook()
    nb.cells = [
        nbformat.v4.new_markdown_cell(MARKDOWN, id="intro"),
        nbformat.v4.new_code_cell(CODE, id="code"),
        nbformat.v4.new_markdown_cell("### Exercise 01.1 (compute): a task", id="task"),
        nbformat.v4.new_code_cell(
            "### BEGIN SOLUTION\nanswer = 1  # the answer\n### END SOLUTION\ncheck('01.1', answer)",
            id="ans",
        ),
    ]
    return nb


def _units(nb):
    return translate.notebook_units(nb, "solutions/01_x.ipynb")


def _translated_catalogue(nb):
    po = translate.update_catalogue(translate.new_catalogue("zh"), _units(nb))
    for entry in po:
        entry.msgstr = ZH.get(entry.msgid, "")
    return po


def test_units_are_paragraphs_comments_and_labels_with_cell_ids_as_contexts():
    units = _units(_english())
    texts = {u.context: u.text for _, u in units}
    assert texts["intro:1"] == "# Rotations"
    assert texts["intro:2"] == "A rotation matrix is orthogonal.\nIts determinant is +1."
    assert texts["intro:3"] == "- one\n- two"  # display maths and fenced code are no units
    assert len([c for c in texts if c.startswith("intro")]) == 3
    code = [u.text for _, u in units if u.context.startswith("code")]
    assert code == [
        "the angle, in radians",
        "half a radian",
        '"angle:"',
        'f"cos(theta) = {np.cos(theta):.3f}"',
        '"A rotation"',
        '"x axis"',
        '"the textbook vector"',
        '"slamcourse"',  # in the column of labels where a phrase stands
        '"rotation matrix"',
    ]  # phrases in label tables
    assert texts["task"] == "### Exercise 01.1 (compute): a task"  # a cell of one unit: its id
    assert texts["ans"] == "the answer"  # the solution markers are not units
    assert {ref for ref, _ in units} >= {
        ("solutions/01_x.ipynb", "1"),
        ("solutions/01_x.ipynb", "2"),
    }


def _code_without_prose(source):
    """The tokens of ``source`` without its comments and string literals."""
    return [
        (t.type, t.string)
        for t in tokenize.generate_tokens(io.StringIO(source).readline)
        if t.type not in (tokenize.COMMENT, tokenize.STRING)
        and tokenize.tok_name[t.type] not in ("FSTRING_START", "FSTRING_MIDDLE", "FSTRING_END")
    ]


def test_round_trip_through_a_written_catalogue(tmp_path):
    nb = _english()
    path = tmp_path / "zh" / "01_x.po"
    translate.write_catalogue(_translated_catalogue(nb), path)
    po = translate.read_catalogue(path)
    zh = translate.translated_notebook(nb, po)
    assert zh.cells[0].source == MARKDOWN.replace("# Rotations", "# 旋转").replace(
        "A rotation matrix is orthogonal.\nIts determinant is +1.",
        "旋转矩阵是正交矩阵，\n行列式为 +1。",
    ).replace("- one\n- two", "- 一\n- 二")
    code = zh.cells[1].source
    assert "# 角度，单位为弧度\n" in code and "theta = 0.5  # 半个弧度" in code
    assert 'print("角度:", theta)' in code and 'label="x 轴"' in code
    assert 'label = "not a label"' in code and 'print("x")' in code  # not units: English
    assert '("tab:red", "教科书的向量")' in code and '{"matrix": "旋转矩阵"}' in code
    assert _code_without_prose(code) == _code_without_prose(CODE)
    assert zh.cells[3].source == (
        "### BEGIN SOLUTION\nanswer = 1  # the answer\n### END SOLUTION\ncheck('01.1', answer)"
    )  # untranslated
    assert nb.cells[1].source == CODE  # the English notebook is untouched
    status = translate.catalogue_status(po, _units(nb))
    assert status.untranslated == ["task", "ans"] and not status.fuzzy and not status.stale
    assert status.translated == status.units - 2


def test_translated_notebooks_keep_the_cell_ids_and_exercise_ids():
    nb = _english()
    zh = translate.translated_notebook(nb, _translated_catalogue(nb))
    assert [c.id for c in zh.cells] == [c.id for c in nb.cells]
    assert [c.cell_type for c in zh.cells] == [c.cell_type for c in nb.cells]
    student, zh_student = build.student_version(nb), build.student_version(zh)
    assert [c.id for c in zh_student.cells] == [c.id for c in student.cells]
    assert zh_student.cells[3].source == student.cells[3].source  # check('01.1', answer)


def test_a_changed_english_paragraph_becomes_fuzzy_and_stays_english():
    nb = _english()
    po = _translated_catalogue(nb)
    nb.cells[0].source = MARKDOWN.replace("is +1.", "is +1, always.")
    po = translate.update_catalogue(po, _units(nb))
    entry = next(e for e in po if e.msgctxt == "intro:2")
    assert "fuzzy" in entry.flags
    assert entry.msgstr == "旋转矩阵是正交矩阵，\n行列式为 +1。"  # kept for review
    assert entry.previous_msgid == "A rotation matrix is orthogonal.\nIts determinant is +1."
    assert '#| "A rotation matrix is orthogonal.\\n"' in str(po)
    zh = translate.translated_notebook(nb, po)
    assert "Its determinant is +1, always." in zh.cells[0].source  # fuzzy: English
    assert "# 旋转" in zh.cells[0].source  # the other paragraphs stay translated
    assert translate.catalogue_status(po, _units(nb)).fuzzy == ["intro:2"]
    entry.flags.remove("fuzzy")  # reviewed: the translation is used again
    entry.msgstr = "旋转矩阵是正交矩阵，\n行列式恒为 +1。"
    assert "行列式恒为 +1。" in translate.translated_notebook(nb, po).cells[0].source


def test_a_removed_cell_becomes_obsolete_and_a_moved_paragraph_keeps_its_translation():
    nb = _english()
    po = _translated_catalogue(nb)
    del nb.cells[1]
    nb.cells[0].source = "A new first paragraph.\n\n" + MARKDOWN
    po = translate.update_catalogue(po, _units(nb))
    obsolete = [e for e in po if e.obsolete]
    assert {e.msgid for e in obsolete} == {k for k in ZH if k in CODE}
    assert '#~ msgid "half a radian"' in str(po)
    moved = next(e for e in po if e.msgid == "# Rotations")
    assert moved.msgctxt == "intro:2" and moved.msgstr == "# 旋转" and not moved.flags
    status = translate.catalogue_status(po, _units(nb))
    assert status.untranslated[0] == "intro:1" and status.obsolete == len(obsolete)
    nb.cells.insert(1, nbformat.v4.new_code_cell(CODE, id="code"))  # back: revived, not fuzzy
    po = translate.update_catalogue(po, _units(nb))
    assert next(e for e in po if e.msgid == "half a radian").msgstr == "半个弧度"
    assert not [e for e in po if e.obsolete]


def test_an_updated_catalogue_is_stable():
    nb = _english()
    po = _translated_catalogue(nb)
    once = str(translate.update_catalogue(po, _units(nb)))
    assert (
        str(translate.update_catalogue(translate.update_catalogue(po, _units(nb)), _units(nb)))
        == once
    )


@pytest.mark.parametrize(
    "bad", ['"角度:" + "x"', 'f"cos 为 {theta:.3f}"', "角度", '"a"\nb = 1', "b'angle:'"]
)
def test_a_string_translation_that_would_change_the_code_is_refused(bad):
    nb = _english()
    po = _translated_catalogue(nb)
    target = 'f"cos(theta) = {np.cos(theta):.3f}"' if bad.startswith("f") else '"angle:"'
    next(e for e in po if e.msgid == target).msgstr = bad
    zh = translate.translated_notebook(nb, po)
    assert target in zh.cells[1].source  # the English literal is kept
    assert translate.catalogue_status(po, _units(nb)).invalid
    ast.parse(zh.cells[1].source)


def _course(tmp_path, translated=True):
    root = tmp_path / "notebooks"
    (root / "solutions").mkdir(parents=True)
    nbformat.write(_english(), root / "solutions" / "01_x.ipynb")
    po = _translated_catalogue(_english())
    for entry in po:
        entry.msgstr = entry.msgstr or (entry.msgid if translated else "")
    translate.write_catalogue(po, translate.catalogue_path(root, "zh", root / "01_x.ipynb"))
    course = translate.update_catalogue(translate.new_catalogue("zh"), translate.course_units())
    for entry in course:
        entry.msgstr = {
            "answer": "在此写下你的答案",
            "code": "在此写下你的代码",
            "markdown": "*在此写下你的答案。*",
        }[entry.msgctxt.split(":")[1]]
    translate.write_catalogue(course, translate.catalogue_path(root, "zh"))
    return root


def test_the_chinese_student_notebook_has_translated_placeholders(tmp_path):
    root = _course(tmp_path)
    edition = build.Edition(root, "zh")
    student = edition.student(edition.solution(root / "solutions" / "01_x.ipynb"))
    assert student.cells[3].source == "answer = ...  # 在此写下你的答案\ncheck('01.1', answer)"
    assert (
        build.Edition(root)
        .student(nbformat.read(root / "solutions" / "01_x.ipynb", 4))
        .cells[3]
        .source.startswith("answer = ...  # your answer")
    )


def test_check_names_the_notebook_and_the_cells_of_a_stale_translation(tmp_path):
    root = _course(tmp_path, translated=False)
    english = nbformat.read(root / "solutions" / "01_x.ipynb", as_version=4)
    english.cells[2].source += " (changed)"
    nbformat.write(english, root / "solutions" / "01_x.ipynb")
    report = build.Report()
    build._stale_sources(build.Edition(root, "zh"), build.solution_paths(root), report)
    text = "\n".join(report.out_of_date)
    assert "01_x.po: out of date" in text and "task" in text  # changed English, not updated
    assert "01_x.po: untranslated (2): code:2, ans" not in text
    assert "untranslated" in text and "ans" in text
    assert str(root / "zh" / "solutions" / "01_x.ipynb") + ": missing" in text
    po_path = translate.catalogue_path(root, "zh", root / "01_x.ipynb")
    po = translate.update_catalogue(
        translate.read_catalogue(po_path), translate.notebook_units(english, "")
    )
    assert translate.catalogue_status(po, translate.notebook_units(english, "")).fuzzy == []
    translate.write_catalogue(po, po_path)
    report = build.Report()
    build._stale_sources(build.Edition(root, "zh"), build.solution_paths(root), report)
    assert not any("out of date" in line for line in report.out_of_date)


def test_start_copies_the_chinese_edition_under_the_same_names(tmp_path):
    root = _course(tmp_path)
    edition = build.Edition(root, "zh")
    solution = edition.solution(root / "solutions" / "01_x.ipynb")
    (root / "zh" / "solutions").mkdir(parents=True)
    (root / "data").mkdir()
    (root / "data" / "d.txt").write_text("1")
    nbformat.write(solution, root / "zh" / "solutions" / "00_start_here.ipynb")
    nbformat.write(edition.student(solution), root / "zh" / "00_start_here.ipynb")
    report = start.start(tmp_path / "work", root=root, solutions=True, lang="zh")
    assert sorted(p.relative_to(tmp_path / "work").as_posix() for p in report.copied) == [
        "00_start_here.ipynb",
        "data/d.txt",
        "solutions/00_start_here.ipynb",
    ]
    copied = nbformat.read(tmp_path / "work" / "00_start_here.ipynb", as_version=4)
    assert copied.cells[0].source.startswith("# 旋转")
    with pytest.raises(FileNotFoundError, match="zh"):
        start.start(tmp_path / "work2", root=root, lang="zh-TW")


def test_words_inside_fields_and_literals_split_over_lines_may_be_translated():
    source = (
        "print(f\"worst error {'below' if err < 1e-15 else 'above'} 1e-15, \"\n"
        '      f"at {n:d} points")\n'
    )
    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_code_cell(source, id="c")]
    units = _units(nb)
    po = translate.update_catalogue(translate.new_catalogue("zh"), units)
    ok = "f\"最大误差{'低于' if err < 1e-15 else '高于'} 1e-15, \"\n      f\"共 {n:d} 个点\""
    for text, expected in (
        (ok, None),
        (ok.replace("err < 1e-15", "err < 1e-12"), "fields"),
        (ok.replace("{n:d}", "{n:x}"), "fields"),
        ("'最大误差'", "kind"),
    ):
        po[0].msgstr = text
        error = translate.translation_error(units[0][1], text)
        assert (error is None) if expected is None else (expected in error)
        zh = translate.translated_notebook(nb, po).cells[0].source
        assert zh == (source.replace(units[0][1].text, ok) if expected is None else source)


def test_update_creates_a_language_and_reports_what_is_left(tmp_path):
    root = tmp_path / "notebooks"
    (root / "solutions").mkdir(parents=True)
    nbformat.write(_english(), root / "solutions" / "01_x.ipynb")
    report = translate.update(root, ["fr"])
    assert sorted(report.statuses) == ["fr/01_x.po", "fr/course.po"]
    assert len(report.written) == 2 and files.languages(root) == ["fr"]
    status = report.statuses["fr/01_x.po"]
    assert status.units == len(_units(_english())) and status.translated == 0
    assert status.untranslated[:2] == ["intro:1", "intro:2"] and not status.ok
    assert translate.update(root, ["fr"]).written == []  # nothing changed: nothing rewritten


SOLUTIONS = sorted((files.course_root() / "solutions").glob("[0-9][0-9]_*.ipynb"))


def _marked(unit):
    """A stand-in translation of any unit: its English with a Chinese word added."""
    if unit.kind == "string":
        node = ast.parse(f"(\n{unit.text}\n)", mode="eval").body
        return (
            unit.text
            if isinstance(node, ast.JoinedStr) or "\n" in unit.text
            else (repr(node.value + " 译"))
        )
    return unit.text + " 译"


@pytest.mark.parametrize("path", SOLUTIONS, ids=[p.stem[:2] for p in SOLUTIONS])
def test_every_course_notebook_translates_into_code_that_parses_and_strips_alike(path):
    nb = nbformat.read(path, as_version=4)
    units = translate.notebook_units(nb, path.name)
    po = translate.update_catalogue(translate.new_catalogue("zh"), units)
    for (_, unit), entry in zip(units, po, strict=True):
        entry.msgstr = _marked(unit)
        assert translate.translation_error(unit, entry.msgstr) is None, unit.context
    zh = translate.translated_notebook(nb, po)
    for english, cell in zip(nb.cells, zh.cells, strict=True):
        assert cell.id == english.id and cell.cell_type == english.cell_type
        if cell.cell_type == "code" and not cell.source.startswith(("%", "!")):
            # the code is the English one; only the setup sets the checks' language
            code = (
                translate.setup_cell("zh")
                if english.source == translate.SETUP_CELL
                else english.source
            )
            assert _code_without_prose(cell.source) == _code_without_prose(code)
    student, zh_student = build.student_version(nb), build.student_version(zh)
    assert [c.id for c in zh_student.cells] == [c.id for c in student.cells]
    sources = {cell.id: cell.source for cell in zh.cells}
    for (_, unit), entry in zip(units, po, strict=True):  # every unit's translation is in place
        assert entry.msgstr in sources[translate._cell_of(unit.context)], unit.context


#: A cell with a unit of every kind that :func:`translate._label_literals` finds, and the
#: literals that the code looks up or compares, which must stay code.
LABELS = '''
def band(x, high):
    """The band a rounding error lies in."""
    inside = f"below {high:.0e}"
    return "exact" if x == 0 else f"{x:.0e} (absolute)" if x < high else inside
paths = {"slerp": 1, "Euler angles interpolated": 2}
colors = {"slerp": "tab:blue", "Euler angles interpolated": "tab:red"}
conversions = {("matrix", "rotvec"): 1}
groups = {"random": 1, "quat": 2}
names = {"matrix": "matrix", "rotvec": "rotation vector"}
panels = [
    ("a title", [(x, "R00 entry", "red"), (x, "R01 entry", "green")]),
    ("angles", [(x, "yaw", "blue", {"linestyle": "--"}), (x, "pitch", "green")]),
]
fig, axs = plot_signal_panels(x, panels, "angle of the turn", ["value", "degrees"])
table(["solver", "error"], [[groups["quat"], names[k]] for k in conversions])
ax.plot(x, label="start" if ok else "start = {0}")
fig.legend(handles, ["yaw ring", "pitch"])
what, measured = text.split(", got ", 1)
'''


def _texts(source):
    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_code_cell(source, id="c")]
    return [u.text for _, u in _units(nb)]


def test_every_kind_of_label_is_a_unit_and_what_the_code_looks_up_is_not():
    texts = _texts(LABELS)
    assert texts == [
        '"""The band a rounding error lies in."""',  # a docstring
        'f"below {high:.0e}"',  # an f-string with a space: a text for a reader
        '"exact"',  # the other branch of a conditional whose branch is a unit
        'f"{x:.0e} (absolute)"',
        '"slerp"',  # a one-word key of a dict with a phrase as a key ...
        '"Euler angles interpolated"',
        '"slerp"',
        '"Euler angles interpolated"',
        '"matrix"',  # ... the one-word values of a dict with a phrase as a value
        '"rotation vector"',
        '"a title"',
        '"R00 entry"',  # the label column of the lines of every panel
        '"R01 entry"',
        '"angles"',  # the titles' column: one word, beside the phrase "a title"
        '"yaw"',
        '"pitch"',
        '"angle of the turn"',  # plot_signal_panels(x, panels, xlabel, ylabels): by position
        '"value"',
        '"degrees"',
        '"solver"',  # table(header, rows): the header, one-word titles too
        '"error"',
        '"start"',  # label= a if c else b: both branches
        '"start = {0}"',
        '"yaw ring"',  # legend(handles, labels): the list of labels
        '"pitch"',
    ]
    for code in ('"tab:blue"', '"red"', '"quat"', '"random"', '", got "', '"rotvec"'):
        assert code not in texts  # colours, lookup keys, split patterns: code


def test_the_label_parameters_of_the_course_figures_come_from_their_signatures():
    positions = translate._viz_label_positions()
    assert positions["plot_signal_panels"] == {2: "xlabel", 3: "ylabels"}
    assert positions["table"] == {0: "header"}
    assert positions["new_3d_axes"] == {2: "title", 3: "labels"}
    assert positions["plot_frame"] == {2: "label"}


def test_display_maths_is_a_unit_only_with_words_in_text():
    nb = nbformat.v4.new_notebook()
    nb.cells = [
        nbformat.v4.new_markdown_cell(
            "Words.\n\n$$R = R_z(\\psi) \\quad \\text{(the convention)}$$\n\n"
            "$$\\mathrm{tr}\\, R = 1 + 2 \\cos\\theta$$\n\n$$x \\text{ = } y$$",
            id="m",
        )
    ]
    assert [u.text for _, u in _units(nb)] == [
        "Words.",
        "$$R = R_z(\\psi) \\quad \\text{(the convention)}$$",
    ]


def test_new_kinds_of_units_translate_into_code_that_runs_alike():
    """The translated labels go where the English ones were; the code around them is kept."""
    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_code_cell(LABELS, id="c")]
    units = _units(nb)
    po = translate.update_catalogue(translate.new_catalogue("zh"), units)
    for (_, unit), entry in zip(units, po, strict=True):
        entry.msgstr = _marked(unit) if "{" not in unit.text else unit.text
    code = translate.translated_notebook(nb, po).cells[0].source
    assert _code_without_prose(code) == _code_without_prose(LABELS)
    assert "{'slerp 译': \"tab:blue\", 'Euler angles interpolated 译': \"tab:red\"}" in code
    assert 'text.split(", got ", 1)' in code and 'groups["quat"]' in code
