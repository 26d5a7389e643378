"""The catalogues of the exercise checks' messages: collected from the code, kept in step.

The checks (``slamcourse/exercises/``) write every text a student reads in English, as a
template of :func:`slamcourse.exercises.say` or as a literal ``todo=``, ``verified=``,
``hints=`` or ``reveal=`` of ``@exercise(...)`` (see ``slamcourse/exercises/_language.py``).
This module finds them with :mod:`ast`, module by module, and keeps one gettext catalogue per
module and language, ``slamcourse/exercises/locale/LANG/MODULE.po``, in step with them the way
:func:`~slamcourse.course.translate.update_catalogue` keeps a notebook's: a new message is added
untranslated, a changed one becomes ``fuzzy`` with its old translation and old English, a
removed one obsolete. The catalogues live in the package (not in ``notebooks/translations``)
because the checks read them at run time, also from an installed wheel. Each entry's ``msgctxt``
is its module (``nb03``), ``#:`` its file and line.
"""

from __future__ import annotations

import ast
import difflib
import inspect
from dataclasses import dataclass
from pathlib import Path

import polib

from ..exercises._language import LOCALE, fields
from .translate import (
    _NOTES,
    CatalogueStatus,
    Unit,
    new_catalogue,
    read_catalogue,
    write_catalogue,
)

#: How similar (difflib's ratio) an old message must be to count as the one that changed.
SIMILAR = 0.6

#: The folder of the checks' modules.
EXERCISES = LOCALE.parent
#: The keywords of ``@exercise(...)`` whose literal texts are translated.
TEXT_KEYWORDS = ("todo", "verified", "reveal", "hints")
#: The modules whose messages belong to no notebook: the framework, always refreshed.
SHARED = ("__init__", "_diagnosis", "_framework", "_hints", "_shortcuts", "_symbolic")


@dataclass(frozen=True)
class CheckMessage:
    """One message of a check: its English, kind (``template`` or ``text``) and line."""

    text: str
    kind: str
    line: int


def _literal(node: ast.expr) -> str | None:
    return node.value if isinstance(node, ast.Constant) and isinstance(node.value, str) else None


def _name(func: ast.expr) -> str:
    return func.id if isinstance(func, ast.Name) else getattr(func, "attr", "")


def module_messages(path: Path) -> list[CheckMessage]:
    """The messages of one checks' module, in the order of the source, each once.

    A ``say(...)``'s first argument is a template; the literal ``todo``, ``verified``,
    ``reveal`` and each of the ``hints`` of ``exercise(...)`` are fixed texts.
    """
    found: dict[str, CheckMessage] = {}

    def add(node: ast.expr, kind: str) -> None:
        text = _literal(node)
        if text and text not in found:
            found[text] = CheckMessage(text, kind, node.lineno)

    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if not isinstance(node, ast.Call):
            continue
        if _name(node.func) == "say" and node.args:
            add(node.args[0], "template")
        elif _name(node.func) == "exercise":
            for keyword in node.keywords:
                if keyword.arg in TEXT_KEYWORDS:
                    items = (
                        keyword.value.elts
                        if isinstance(keyword.value, (ast.Tuple, ast.List))
                        else [keyword.value]
                    )
                    for item in items:
                        add(item, "text")
    return sorted(found.values(), key=lambda m: m.line)


def registered_messages(module: Path) -> list[CheckMessage]:
    """The fixed texts of the exercises registered by ``module``, also those the code computes
    (a ``reveal=`` joined from a table): what :func:`module_messages` cannot read."""
    from ..exercises import load_all

    name = f"slamcourse.exercises.{module.stem}"
    found = []
    for ex in load_all().values():
        check = inspect.unwrap(ex.check)  # the module's own function, not exercise()'s wrapper
        if check.__module__ == name:
            line = check.__code__.co_firstlineno
            found += [
                CheckMessage(text, "text", line)
                for text in (ex.todo, ex.verified, *ex.hints, ex.reveal)
                if text
            ]
    return found


def check_modules(only: list[str] | None = None) -> list[Path]:
    """The checks' modules: the shared ones and ``nbNN.py`` (only those of the notebooks
    ``only`` names, e.g. ``["03"]``), without those that have no message."""
    paths = [EXERCISES / f"{name}.py" for name in SHARED]
    notebooks = sorted(EXERCISES.glob("nb[0-9][0-9].py"))
    if only:
        notebooks = [p for p in notebooks if any(p.stem[2:].startswith(o[:2]) for o in only)]
    return [p for p in paths + notebooks if p.exists() and module_messages(p)]


def check_catalogue_path(lang: str, module: Path) -> Path:
    """``slamcourse/exercises/locale/LANG/MODULE.po``."""
    return LOCALE / lang / f"{module.stem}.po"


def units(module: Path) -> list[tuple[tuple[str, str], Unit]]:
    """The messages of ``module`` as units of :func:`~.translate.update_catalogue`."""
    source = f"slamcourse/exercises/{module.name}"
    messages = module_messages(module)
    known = {m.text for m in messages}
    messages += [
        m for m in registered_messages(module) if m.text not in known and not known.add(m.text)
    ]
    return [((source, str(m.line)), Unit(0, 0, m.text, m.kind, module.stem)) for m in messages]


def update_catalogue(po: polib.POFile, module_units) -> polib.POFile:
    """``po`` refreshed from a module's messages (``msgmerge``'s rules, matched by English).

    A message whose English is in ``po`` keeps its entry (also one that comes back from
    obsolete); a new message gets the translation of the most similar old message that no
    longer exists (a ratio of at least :data:`SIMILAR`), marked ``fuzzy`` with the old English as
    ``#| msgid``, else an empty entry; old entries no message uses become obsolete if they were
    translated, else they are dropped.
    """
    old = list(po)
    by_text = {e.msgid: e for e in old}
    used: set[int] = set()
    out = new_catalogue(po.metadata.get("Language", ""))
    out.metadata.update(po.metadata)
    changed = []
    for reference, unit in module_units:
        entry = polib.POEntry(
            msgctxt=unit.context,
            msgid=unit.text,
            occurrences=[reference],
            comment=_NOTES[unit.kind],
        )
        match = by_text.get(unit.text)
        if match is not None:
            used.add(id(match))
            entry.msgstr, entry.flags = match.msgstr, list(match.flags)
            entry.previous_msgid = match.previous_msgid if "fuzzy" in match.flags else None
        else:
            changed.append(entry)
        out.append(entry)
    for entry in changed:
        ratio, match = max(
            (
                (difflib.SequenceMatcher(None, e.msgid, entry.msgid).ratio(), i)
                for i, e in enumerate(old)
                if id(e) not in used and e.msgstr
            ),
            default=(0.0, None),
        )
        if match is not None and ratio >= SIMILAR:
            used.add(id(old[match]))
            entry.msgstr, entry.flags = old[match].msgstr, ["fuzzy"]
            entry.previous_msgid = old[match].previous_msgid or old[match].msgid
    for e in old:
        if id(e) not in used and e.msgstr:
            e.obsolete, e.occurrences = True, []
            out.append(e)
    return out


def _with_flags(po: polib.POFile) -> polib.POFile:
    """Mark the templates ``python-brace-format``, as PO editors expect of ``{...}`` fields."""
    for entry in po:
        if not entry.obsolete and fields(entry.msgid) and "python-brace-format" not in entry.flags:
            entry.flags.append("python-brace-format")
    return po


def status(po: polib.POFile, module_units) -> CatalogueStatus:
    """What keeps a checks' catalogue from being complete and current; the problems are named by
    the beginning of their English."""
    found, entries = CatalogueStatus(), {e.msgid: e for e in po if not e.obsolete}
    for _, unit in module_units:
        found.units += 1
        entry, name = entries.pop(unit.text, None), repr(unit.text[:50])
        if entry is None:
            found.stale.append(name)
        elif "fuzzy" in entry.flags:
            found.fuzzy.append(name)
        elif not entry.msgstr:
            found.untranslated.append(name)
        elif fields(entry.msgstr) != fields(entry.msgid):
            found.invalid.append(name)
        else:
            found.translated += 1
    found.stale += [repr(text[:50]) for text in entries]
    found.obsolete = sum(e.obsolete for e in po)
    return found


def update(lang: str, only: list[str] | None = None) -> dict[Path, tuple[CatalogueStatus, bool]]:
    """Refresh (create where missing) the checks' catalogues of ``lang``; each one's state and
    whether it was written."""
    out = {}
    for module in check_modules(only):
        path, module_units = check_catalogue_path(lang, module), units(module)
        old = path.read_text(encoding="utf-8") if path.exists() else None
        po = _with_flags(update_catalogue(read_catalogue(path), module_units))
        po.metadata["Project-Id-Version"] = "slamcourse checks"
        written = str(po) + "\n" != old
        if written:
            write_catalogue(po, path)
        out[path] = status(po, module_units), written
    return out


def problems(lang: str) -> list[str]:
    """Why the checks' catalogues of ``lang`` that exist are not complete and current: one line
    per catalogue and kind of problem (a module without a catalogue yet speaks English)."""
    out = []
    for module in check_modules():
        path = check_catalogue_path(lang, module)
        if path.exists():
            found = status(read_catalogue(path), units(module))
            out += [f"{path}: {line}" for line in found.lines()]
    return out
