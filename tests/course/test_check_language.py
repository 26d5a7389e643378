"""The checks speak the notebook's language: the switch, the catalogues and how they are kept.

That every answer gets the same status and mistake name in every language, and that the checks
of the translated notebooks leave nothing English, is asserted for every answer of the exercise
tests by ``tests/exercise_helpers.py``.
"""

import textwrap

import nbformat
import pytest

from slamcourse.course.translate import (
    SETUP_CELL,
    new_catalogue,
    translated_notebook,
)
from slamcourse.course.translate_checks import (
    check_catalogue_path,
    check_modules,
    module_messages,
    problems,
    status,
    units,
    update_catalogue,
)
from slamcourse.exercises import LANGUAGE_VARIABLE, _language, language, load_all, run_check
from slamcourse.exercises._language import read_po, say, speaking, translate

load_all()  # register every notebook's checks before run_check is called


@pytest.fixture(autouse=True)
def _fresh_language(monkeypatch):
    monkeypatch.delenv(LANGUAGE_VARIABLE, raising=False)
    _language.reset_language()
    yield
    _language.reset_language()


def test_the_language_is_set_in_the_kernel_else_by_the_environment(monkeypatch):
    assert language() == "en"
    monkeypatch.setenv(LANGUAGE_VARIABLE, "zh_CN.UTF-8")
    assert language() == "zh"  # read at every call
    assert run_check("01.1", None).startswith("练习 01.1：尚未作答 - ")
    monkeypatch.setenv(LANGUAGE_VARIABLE, "fr")  # no catalogue: English
    assert language() == "en"
    language("zh")
    assert language() == "zh"
    with speaking("en"):
        assert run_check("01.1", None).startswith("Exercise 01.1: not attempted yet - ")
    assert language() == "zh"
    with pytest.raises(ValueError, match="'klingon'"):
        language("klingon")


def test_the_setup_of_a_chinese_notebook_sets_the_language(monkeypatch):
    from slamcourse.course import notebook

    for name in ("_setup_matplotlib", "_setup_sympy"):  # global state of the process: kept
        monkeypatch.setattr(notebook, name, lambda: None)
    monkeypatch.setattr(notebook.np, "set_printoptions", lambda **options: None)
    setup = notebook.setup
    setup()
    assert language() == "en"
    setup(lang="zh")
    assert language() == "zh"


def test_the_zh_build_writes_the_language_into_the_setup_cell():
    nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell(SETUP_CELL)])
    zh = translated_notebook(nb, new_catalogue("zh"))
    assert zh.cells[0].source == SETUP_CELL.replace("setup()", 'setup(lang="zh")')


def test_a_translation_is_used_only_if_reviewed_and_with_the_same_fields(tmp_path, monkeypatch):
    po = tmp_path / "zh" / "nb99.po"
    po.parent.mkdir()
    po.write_text(
        textwrap.dedent("""\
        msgid "{what} is off"
        msgstr "{what} 不对"

        #, fuzzy
        msgid "old text"
        msgstr "旧的"

        msgid "{what} has {n}"
        msgstr "{what} 有 {m}"

        msgid ""
        "long "
        "text"
        msgstr "长"
        """),
        encoding="utf-8",
    )
    assert read_po(po) == {
        "{what} is off": "{what} 不对",
        "{what} has {n}": "{what} 有 {m}",
        "long text": "长",
    }
    monkeypatch.setattr(_language, "LOCALE", tmp_path)
    monkeypatch.setattr(_language, "_catalogues", {})
    with speaking("zh"):
        inner = say("{what} is off", what="R")
        assert (inner, inner.english) == ("R 不对", "R is off")
        outer = say("{what} has {n}", what=inner, n=3)  # fields differ: English, from English
        assert (outer, outer.english) == ("R is off has 3", "R is off has 3")
        assert translate("old text") == "old text"  # fuzzy: not used
        assert translate("long text") == "长"


def test_the_messages_are_collected_from_the_code(tmp_path):
    module = tmp_path / "nb99.py"
    module.write_text(
        textwrap.dedent("""\
        @exercise("99.1", kind="compute", todo="set x", verified="x is right",
                  hints=("first", "second"))
        def check(answer):
            where = say("for {case}", case=1)
            raise NotYetRight(say("{where}, x is off", where=where), say("think again"), "off")
        """),
        encoding="utf-8",
    )
    texts = [m.text for m in module_messages(module)]
    assert texts == [
        "set x",
        "x is right",
        "first",
        "second",
        "for {case}",
        "{where}, x is off",
        "think again",
    ]


def test_a_changed_message_becomes_fuzzy_and_a_new_one_untranslated(tmp_path):
    module = tmp_path / "nb99.py"
    module.write_text('say("the angle is off")\nsay("a second message")\n', encoding="utf-8")
    po = update_catalogue(new_catalogue("zh"), units(module))
    for entry in po:
        entry.msgstr = "译文"
    assert status(po, units(module)).ok
    module.write_text('say("the angle is off by much")\nsay("zzz")\n', encoding="utf-8")
    po = update_catalogue(po, units(module))
    found = status(po, units(module))
    assert (found.fuzzy, found.untranslated) == (["'the angle is off by much'"], ["'zzz'"])
    assert not found.ok


def test_every_registered_text_is_in_its_modules_catalogue():
    for ex in load_all().values():
        module = next(p for p in check_modules() if ex.check.__module__.endswith(p.stem))
        collected = {unit.text for _, unit in units(module)}
        texts = (ex.todo, ex.verified, *ex.hints, *([ex.reveal] if ex.reveal else []))
        assert set(texts) <= collected, ex.id


def test_the_chinese_catalogues_of_the_translated_checks_are_complete():
    for name in (
        "_diagnosis",
        "_framework",
        "_hints",
        "_shortcuts",
        "_symbolic",
        "nb01",
        "nb02",
        "nb03",
    ):
        module = next(p for p in check_modules() if p.stem == name)
        assert check_catalogue_path("zh", module).exists(), name
    assert problems("zh") == []
