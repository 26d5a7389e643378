"""The course in other languages: gettext catalogues of the English notebooks' prose.

The English solution notebooks are the source of every edition. A translation is a set of gettext
catalogues, ``notebooks/translations/LANG/NN_name.po`` (one per notebook, any PO editor opens
them) and ``notebooks/translations/LANG/course.po`` (what the build itself writes into a student
notebook: the placeholders of the answers). :func:`translated_notebook` makes the solution
notebook of ``LANG`` from the English one and its catalogue; the build strips it into the student
notebook exactly as it strips the English one, so cell ids, exercise ids and code are the same in
both languages by construction.

A *unit* is what a translator translates, identified by its ``msgctxt``: the cell id, followed by
``:k`` (k = 1, 2, ...) when the cell has several units.

- Markdown cell: each paragraph (lines up to a blank line; a list or a table is one paragraph).
  Fenced code, display maths (``$$ ... $$`` alone, unless a ``\\text{...}`` in it has words),
  solution markers and text with no word in it are not units: they are copied from the English.
- Code cell: the code is the English one. Units are its comments (the text after ``#``, found with
  :mod:`tokenize`), its docstrings, and the string literals that are printed labels or figure
  texts (found with :mod:`ast`, :func:`_label_literals`):

  - the literal arguments of ``print``, ``set_title``, ``legend``, ... (:data:`LABEL_CALLS`), the
    values of the keywords ``label=``, ``title=``, ``header=``, ... (:data:`LABEL_KEYWORDS`)
    in any call, and the arguments that the course's own figure and table functions
    (:data:`VIZ_MODULES`: ``plot_signal_panels(x, panels, xlabel, ylabels)``,
    ``table(header, rows)``, ...) take in a parameter of such a name, read from their
    signatures; a list or tuple there is a list of labels, each item one (``["value",
    "degrees"]``), and both branches of ``a if c else b`` are;
  - the *phrases* (literals with a space) that are items of a tuple or a list, or keys or values
    of a dict: the tables of labels a figure or a printout loops over. In such a table, a column
    in which a phrase stands is a column of labels, its one-word items too: the keys of a dict
    with a phrase as a key (``{"slerp": ..., "Euler angles interpolated": ...}``), its values if
    one value is a phrase, and the items at one position of a list of tuples (also of lists of
    tuples nested at one position, as ``plot_signal_panels``'s panels and their lines are);
  - an f-string with a space outside its ``{...}`` fields (``f"below {high:.0e}"``: a text made
    for a reader), and the other branch of a conditional expression whose one branch is a unit.

  What the code looks up or compares is not offered unless it stands in such a place: a
  one-word key of a dict without phrases (``g["quat"]``), a colour, a format, a ``split``
  pattern. A string's ``msgid`` is the literal as written, quotes and prefix included; its
  translation must be a literal of the same kind with the same ``{...}`` fields, or it is
  refused and the English kept.

A unit whose entry is missing, untranslated or ``fuzzy`` stays English in the output, and
:func:`catalogue_status` names it. :func:`update_catalogue` refreshes a catalogue from the
English notebook the way ``msgmerge`` does: new units are added untranslated, a changed unit
becomes ``fuzzy`` (its old translation kept and the old English as ``#| msgid``), a unit that
disappeared becomes obsolete (``#~``).
"""

from __future__ import annotations

import ast
import copy
import difflib
import functools
import io
import re
import tokenize
from dataclasses import dataclass, field
from pathlib import Path

import polib

from .files import TRANSLATIONS, catalogue_path

#: Line width of the catalogues as written (PO editors rewrap as they like; nothing depends on it).
WRAP = 100

#: Calls whose literal arguments are printed labels or figure texts.
LABEL_CALLS = {
    "print",
    "legend",
    "set_title",
    "set_xlabel",
    "set_ylabel",
    "set_zlabel",
    "suptitle",
    "title",
    "xlabel",
    "ylabel",
    "zlabel",
    "text",
    "text2D",
    "annotate",
}
#: Parameters whose literal values are figure texts or printed labels: as keywords of any call,
#: and by position in the calls of the functions of :data:`VIZ_MODULES` that have them.
LABEL_KEYWORDS = {"label", "labels", "title", "xlabel", "ylabel", "ylabels", "zlabel", "header"}
#: The course's own figure and table modules, whose functions' label parameters are read from
#: their signatures (:func:`_viz_label_positions`).
VIZ_MODULES = ("slamcourse.viz.plot", "slamcourse.viz.table", "slamcourse.viz.gimbal")
#: Comments that are instructions to tools, never prose.
_TOOL_COMMENT = re.compile(r"#+\s*(noqa|type:|fmt:|pragma|BEGIN SOLUTION|END SOLUTION)")
_WORD = re.compile(r"[^\W\d_]{2,}")  # two letters in a row: the text has a word to translate
_FENCE = re.compile(r"^\s*(```|~~~)")
_MARKER = re.compile(r"^\s*### (BEGIN|END) SOLUTION\s*$")
_MATHS_TEXT = re.compile(r"\\text\{[^}]*[^\W\d_]{2,}")  # \text{...} with a word in display maths


# --- units: what a translator translates ----------------------------------------------------


@dataclass
class Unit:
    """One translatable piece of a cell: where it is in the cell's source and its text."""

    start: int  # character offsets in the cell's source
    end: int
    text: str  # the msgid
    kind: str  # "markdown", "comment" or "string"
    context: str = ""  # the msgctxt, set once the cell's units are known


def _markdown_units(source: str) -> list[Unit]:
    """The paragraphs of a markdown cell that have words to translate."""
    units, lines, offset = [], source.splitlines(keepends=True), 0
    block: list[str] = []
    block_start = 0
    fence = False

    def close() -> None:
        text = "".join(block).rstrip("\n")
        is_maths = text.startswith("$$") and text.endswith("$$") and not _MATHS_TEXT.search(text)
        if block and not fence_block and not is_maths and _WORD.search(text):
            units.append(Unit(block_start, block_start + len(text), text, "markdown"))
        block.clear()

    fence_block = False
    for line in lines:
        if fence:
            block.append(line)
            if _FENCE.match(line):
                fence = False
                close()
        elif _FENCE.match(line):
            close()
            fence, fence_block, block_start = True, True, offset
            block.append(line)
        elif not line.strip() or _MARKER.match(line):
            close()
        else:
            if not block:
                block_start, fence_block = offset, False
            block.append(line)
        offset += len(line)
    close()
    return units


def _offsets(source: str) -> list[int]:
    """The character offset of the start of each line (1-based line numbers: index 0 unused)."""
    starts, total = [0, 0], 0
    for line in source.splitlines(keepends=True):
        total += len(line)
        starts.append(total)
    return starts


def _char_offset(source_lines: list[str], starts: list[int], line: int, byte_col: int) -> int:
    """The character offset of ``ast``'s (line, UTF-8 byte column) position."""
    text = source_lines[line - 1].encode("utf-8")[:byte_col].decode("utf-8")
    return starts[line] + len(text)


@functools.cache
def _viz_label_positions() -> dict[str, dict[int, str]]:
    """The label parameters of the functions of :data:`VIZ_MODULES`, by position: function name
    -> {index of the positional argument: parameter name} (``table`` -> ``{0: "header"}``)."""
    import importlib
    import inspect

    out: dict[str, dict[int, str]] = {}
    for module in map(importlib.import_module, VIZ_MODULES):
        for name, function in vars(module).items():
            if name.startswith("_") or not inspect.isfunction(function):
                continue
            if function.__module__ != module.__name__:
                continue
            positional = [
                p.name
                for p in inspect.signature(function).parameters.values()
                if p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD)
            ]
            labels = {i: p for i, p in enumerate(positional) if p in LABEL_KEYWORDS}
            if labels:
                out[name] = labels
    return out


def _label_values(node: ast.expr) -> list[ast.expr]:
    """The string literals that a label argument ``node`` gives: itself, the items of a list or
    tuple of labels, the branches of a conditional expression."""
    if _is_string(node):
        return [node]
    if isinstance(node, (ast.List, ast.Tuple)):
        return [v for item in node.elts for v in _label_values(item)]
    if isinstance(node, ast.IfExp):
        return _label_values(node.body) + _label_values(node.orelse)
    return []


def _is_phrase(node: ast.AST | None) -> bool:
    """A string literal with a space between its words (outside its fields)."""
    return node is not None and _is_string(node) and " " in _literal_words(node).strip()


def _rows(node: ast.AST) -> list[ast.Tuple]:
    """The rows of a table literal: the items of a list or tuple that are all tuples."""
    if isinstance(node, (ast.List, ast.Tuple)) and node.elts:
        if all(isinstance(e, ast.Tuple) for e in node.elts):
            return list(node.elts)  # type: ignore[arg-type]
    return []


def _columns(rows: list[ast.Tuple]) -> list[list[ast.expr]]:
    """The columns of a table's rows; a column of tables (a list of tuples in each row) is the
    columns of their rows together: one table split over the rows of another."""
    out = []
    for j in range(max(len(row.elts) for row in rows)):
        column = [row.elts[j] for row in rows if j < len(row.elts)]
        inner = [_rows(item) for item in column]
        if all(inner):
            out += _columns([row for table in inner for row in table])
        else:
            out.append(column)
    return out


def _label_literals(tree: ast.AST) -> list[ast.expr]:
    """The string literals of a parsed cell that are printed labels or figure texts (the rules
    of the module's docstring)."""
    found: list[ast.expr] = []

    def add(values) -> None:
        found.extend(v for v in values if _is_string(v) and all(v is not f for f in found))

    viz = _viz_label_positions()
    for node in ast.walk(tree):
        if not isinstance(node, ast.Call):
            continue
        func = node.func
        name = func.id if isinstance(func, ast.Name) else getattr(func, "attr", None)
        if name in LABEL_CALLS:
            values = list(node.args)
        else:
            values = [a for i, a in enumerate(node.args) if i in viz.get(name or "", {})]
        values += [k.value for k in node.keywords if k.arg in LABEL_KEYWORDS]
        add(v for value in values for v in _label_values(value))
    for node in ast.walk(tree):  # tables of labels: ("purple", "the circle"), {"slerp": ...}
        if isinstance(node, (ast.Tuple, ast.List)):
            add(v for v in node.elts if _is_phrase(v))
            rows = _rows(node)
            for column in _columns(rows) if rows else []:
                if any(map(_is_phrase, column)):
                    add(column)
        elif isinstance(node, ast.Dict):
            for side in (node.keys, node.values):
                if any(map(_is_phrase, side)):
                    add(v for v in side if v is not None)
        elif isinstance(node, ast.JoinedStr) and " " in _literal_words(node):
            add([node])  # an f-string with a space and (below) a word: a text for a reader
    for node in ast.walk(tree):  # "exact" if got == 0 else f"{got:.0e} (absolute)"
        if isinstance(node, ast.IfExp):
            branches = _label_values(node)
            if any(b is f for b in branches for f in found):
                add(branches)
    for node in ast.walk(tree):  # docstrings, like comments
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
            first = node.body[0]
            if isinstance(first, ast.Expr) and _is_string(first.value):
                add([first.value])
    return found


def _is_string(node: ast.AST) -> bool:
    return (isinstance(node, ast.Constant) and isinstance(node.value, str)) or isinstance(
        node, ast.JoinedStr
    )


def _literal_words(node: ast.expr) -> str:
    """The text of a string literal outside its ``{...}`` fields."""
    if isinstance(node, ast.Constant):
        return node.value
    return "".join(v.value for v in node.values if isinstance(v, ast.Constant))


def _code_units(source: str) -> list[Unit]:
    """The comments and label literals of a code cell, in the order they appear."""
    try:
        tree = ast.parse(source)
        tokens = list(tokenize.generate_tokens(io.StringIO(source).readline))
    except (SyntaxError, tokenize.TokenError):  # IPython syntax: the cell stays English
        return []
    lines, starts = source.splitlines(keepends=True), _offsets(source)
    units = []
    for tok in tokens:
        if tok.type != tokenize.COMMENT or _TOOL_COMMENT.match(tok.string):
            continue
        prefix = re.match(r"#+\s*", tok.string).group()
        text = tok.string[len(prefix) :].rstrip()
        if _WORD.search(text):  # tokenize's columns count characters
            start = starts[tok.start[0]] + tok.start[1] + len(prefix)
            units.append(Unit(start, start + len(text), text, "comment"))
    for node in _label_literals(tree):
        if _WORD.search(_literal_words(node)):
            start = _char_offset(lines, starts, node.lineno, node.col_offset)
            end = _char_offset(lines, starts, node.end_lineno, node.end_col_offset)
            units.append(Unit(start, end, source[start:end], "string"))
    units.sort(key=lambda u: (u.start, -u.end))
    return [u for k, u in enumerate(units) if not any(o.end >= u.end for o in units[:k])]


def cell_units(cell) -> list[Unit]:
    """The units of one notebook cell, each with its ``msgctxt``."""
    if cell.cell_type == "markdown":
        units = _markdown_units(cell.source)
    elif cell.cell_type == "code":
        units = _code_units(cell.source)
    else:
        units = []
    for k, unit in enumerate(units, 1):
        unit.context = cell.id if len(units) == 1 else f"{cell.id}:{k}"
    return units


def notebook_units(nb, source: str) -> list[tuple[tuple[str, str], Unit]]:
    """Every unit of a notebook as (its ``#:`` reference, unit), in reading order: the reference
    is the English notebook ``source`` and the cell's number (from 1)."""
    return [((source, str(n)), u) for n, cell in enumerate(nb.cells, 1) for u in cell_units(cell)]


def course_units() -> list[tuple[tuple[str, str], Unit]]:
    """The texts the build writes into a student notebook itself (``course.po``)."""
    from .build import PLACEHOLDERS

    return [
        (
            ("slamcourse/course/build.py", ""),
            Unit(0, len(text), text, "placeholder", f"placeholder:{kind}"),
        )
        for kind, text in PLACEHOLDERS.items()
    ]


# --- the catalogue --------------------------------------------------------------------------

_NOTES = {
    "markdown": "Markdown paragraph: keep the maths ($...$), code (`...`) and link targets.",
    "comment": "Python comment: one line.",
    "string": "Python string literal: keep the quotes, the prefix and every {...} field.",
    "placeholder": "Written by the build where a student writes an answer.",
    "template": "A check's message: keep every {field} (in the order the language needs); the "
    "values are filled in when it is shown.",
    "text": "A check's fixed text: what to do, what a pass verified, a hint or an explanation.",
}


def new_catalogue(lang: str) -> polib.POFile:
    """An empty catalogue of language ``lang``."""
    po = polib.POFile(wrapwidth=WRAP)
    po.metadata = {
        "Project-Id-Version": "slamcourse",
        "Language": lang,
        "MIME-Version": "1.0",
        "Content-Type": "text/plain; charset=UTF-8",
        "Content-Transfer-Encoding": "8bit",
    }
    return po


def read_catalogue(path: Path) -> polib.POFile:
    """The catalogue at ``path`` (an empty one of the folder's language if there is none)."""
    if path.exists():
        return polib.pofile(str(path), wrapwidth=WRAP)
    return new_catalogue(path.parent.name)


def write_catalogue(po: polib.POFile, path: Path) -> None:
    """Save ``po`` at ``path`` (folders created), through a temporary file."""
    from .files import write_atomically

    path.parent.mkdir(parents=True, exist_ok=True)
    write_atomically(path, str(po) + "\n")


def _entries(po: polib.POFile) -> dict[tuple[str, str], polib.POEntry]:
    """The live (not obsolete) entries of ``po`` by (msgctxt, msgid)."""
    return {(e.msgctxt or "", e.msgid): e for e in po if not e.obsolete}


def _translated(entry: polib.POEntry | None) -> bool:
    return entry is not None and bool(entry.msgstr) and "fuzzy" not in entry.flags


def _cell_of(context: str) -> str:
    """The cell id of a msgctxt (``e3130b3d:2`` -> ``e3130b3d``)."""
    return context.rsplit(":", 1)[0] if context[-1:].isdigit() else context


def update_catalogue(po: polib.POFile, units) -> polib.POFile:
    """The catalogue ``po`` refreshed from the English ``units`` (``msgmerge``'s rules).

    ``units`` are (reference, :class:`Unit`) pairs, as :func:`notebook_units` gives them. A unit
    keeps its entry if its English is unchanged (also when it moved within its cell, or comes
    back from obsolete); a unit whose English changed gets the translation of its old entry
    (the same msgctxt, else the most similar old English of the same cell) marked ``fuzzy``,
    with the old English as ``#| msgid``; a new unit gets an empty entry; entries that no unit
    uses any more become obsolete (``#~``) if they were translated, else they are dropped.
    """
    old = list(po)
    by_key = {(e.msgctxt or "", e.msgid): e for e in old}
    used: set[int] = set()
    same: list[polib.POEntry | None] = []  # first every unit whose English is unchanged ...
    for _, unit in units:
        match = by_key.get((unit.context, unit.text))
        if match is None or id(match) in used:
            match = next(
                (
                    e
                    for e in old
                    if id(e) not in used
                    and e.msgid == unit.text
                    and _cell_of(e.msgctxt or "") == _cell_of(unit.context)
                ),
                None,
            )
        if match is not None:
            used.add(id(match))
        same.append(match)
    out = new_catalogue(po.metadata.get("Language", ""))
    out.metadata.update(po.metadata)
    for (reference, unit), match in zip(units, same, strict=True):  # ... then those that changed
        entry = polib.POEntry(
            msgctxt=unit.context,
            msgid=unit.text,
            occurrences=[reference],
            comment=_NOTES[unit.kind],
        )
        if match is not None:  # the same English: its translation and review state carry over
            entry.msgstr, entry.flags = match.msgstr, list(match.flags)
            if "fuzzy" in match.flags:
                entry.previous_msgid = match.previous_msgid
        else:
            match = _changed_entry(old, used, unit)
            if match is not None and match.msgstr:
                entry.msgstr, entry.flags = match.msgstr, ["fuzzy"]
                entry.previous_msgid = match.previous_msgid or match.msgid
            if match is not None:
                used.add(id(match))
        out.append(entry)
    for e in old:
        if id(e) not in used and e.msgstr:
            e.obsolete, e.occurrences = True, []
            out.append(e)
    return out


def _changed_entry(old, used, unit: Unit):
    """The unused old entry that a changed unit most likely was: the same msgctxt, else the
    most similar English (a ratio of at least 0.5) of the same cell."""
    cell = _cell_of(unit.context)
    candidates = [e for e in old if id(e) not in used and _cell_of(e.msgctxt or "") == cell]
    same = [e for e in candidates if e.msgctxt == unit.context]
    if same:
        return same[0]
    best, score = None, 0.5
    for e in candidates:
        ratio = difflib.SequenceMatcher(None, e.msgid, unit.text).ratio()
        if ratio >= score:
            best, score = e, ratio
    return best


@dataclass
class CatalogueStatus:
    """How far a catalogue is from its English: the msgctxts of each kind of problem."""

    units: int = 0
    translated: int = 0
    stale: list[str] = field(default_factory=list)  # not updated since the English changed
    fuzzy: list[str] = field(default_factory=list)  # English changed: translation to review
    untranslated: list[str] = field(default_factory=list)
    invalid: list[str] = field(default_factory=list)  # a code translation that would break code
    obsolete: int = 0

    @property
    def ok(self) -> bool:
        return not (self.stale or self.fuzzy or self.untranslated or self.invalid)

    def lines(self) -> list[str]:
        """One line for each kind of problem, naming the msgctxts (cell ids)."""
        return [
            f"{what} ({len(ids)}): {', '.join(ids)}"
            for what, ids in (
                ("out of date (run `python -m slamcourse translations update`)", self.stale),
                ("fuzzy (the English changed: review)", self.fuzzy),
                ("untranslated", self.untranslated),
                ("invalid (would change the code)", self.invalid),
            )
            if ids
        ]


def catalogue_status(po: polib.POFile, units) -> CatalogueStatus:
    """What in ``po`` keeps the translation of ``units`` from being complete and current."""
    status, entries = CatalogueStatus(), _entries(po)
    for _, unit in units:
        status.units += 1
        entry = entries.pop((unit.context, unit.text), None)
        if entry is None:
            status.stale.append(unit.context)
        elif "fuzzy" in entry.flags:
            status.fuzzy.append(unit.context)
        elif not entry.msgstr:
            status.untranslated.append(unit.context)
        elif translation_error(unit, entry.msgstr):
            status.invalid.append(unit.context)
        else:
            status.translated += 1
    status.stale += [ctxt for ctxt, _ in entries]  # entries of units that are gone
    status.obsolete = sum(e.obsolete for e in po)
    return status


# --- the translated notebook ----------------------------------------------------------------


class _Words(ast.NodeTransformer):
    """Blank every string constant: the words inside a field (``{'below' if ok else
    'above'}``) are prose, the rest of the field is code."""

    def visit_Constant(self, node: ast.Constant) -> ast.Constant:
        return ast.Constant("") if isinstance(node.value, str) else node


def _fields(node: ast.expr) -> list[tuple[str, int, str]]:
    """The code of the ``{...}`` fields of a string literal: expression (its strings blanked),
    conversion and format spec."""
    if not isinstance(node, ast.JoinedStr):
        return []
    return [
        (
            ast.dump(_Words().visit(copy.deepcopy(v.value))),
            v.conversion,
            ast.dump(v.format_spec) if v.format_spec else "",
        )
        for v in node.values
        if isinstance(v, ast.FormattedValue)
    ]


def _literal(text: str) -> ast.expr | None:
    """``text`` parsed as one expression (in parentheses, as a literal split over lines is
    written inside a call), or None."""
    try:
        return ast.parse(f"(\n{text}\n)", mode="eval").body
    except SyntaxError:
        return None


def translation_error(unit: Unit, text: str) -> str | None:
    """Why ``text`` cannot replace ``unit`` in its cell, or None if it can."""
    if unit.kind == "comment" and "\n" in text:
        return "a comment's translation has a line break"
    if unit.kind != "string":
        return None
    new, old = _literal(text), _literal(unit.text)
    if new is None:
        return "not a Python string literal"
    if type(new) is not type(old) or not _is_string(new) or text != text.strip():
        return "not a string literal of the same kind as the English"
    if _fields(new) != _fields(old):
        return "its {...} fields differ from the English"
    return None


def translate_source(cell, po: polib.POFile) -> str:
    """The source of ``cell`` with each translated unit replaced by its translation; units
    missing, untranslated, fuzzy or invalid stay English."""
    entries, source = _entries(po), cell.source
    for unit in reversed(cell_units(cell)):  # from the end, so that the offsets stay valid
        entry = entries.get((unit.context, unit.text))
        if _translated(entry) and not translation_error(unit, entry.msgstr):
            source = source[: unit.start] + entry.msgstr + source[unit.end :]
    return source


#: The first code cell of every English notebook (``tests/test_notebooks_guard.py``).
SETUP_CELL = "from slamcourse.course.notebook import setup; rng = setup()"


def setup_cell(lang: str) -> str:
    """The first code cell of a notebook of ``lang``: the setup, which sets the checks' language
    (``setup(lang="zh")``), so that they answer in it in any Jupyter and any folder."""
    return SETUP_CELL.replace("setup()", f'setup(lang="{lang}")')


def translated_notebook(nb, po: polib.POFile):
    """A copy of the notebook ``nb`` with its prose from the catalogue ``po``, outputs cleared,
    and its setup cell setting the checks' language to the catalogue's."""
    import nbformat

    out = nbformat.from_dict(copy.deepcopy(dict(nb)))
    lang = po.metadata.get("Language", "")
    for cell in out.cells:
        cell.source = translate_source(cell, po)
        if cell.cell_type == "code":
            cell.outputs, cell.execution_count = [], None
            if cell.source == SETUP_CELL and lang:
                cell.source = setup_cell(lang)
    return out


def placeholders(po: polib.POFile) -> dict[str, str]:
    """The build's placeholders (:data:`~slamcourse.course.build.PLACEHOLDERS`) in the
    language of ``course.po``; English where untranslated."""
    entries = _entries(po)
    out = {}
    for _, unit in course_units():
        entry = entries.get((unit.context, unit.text))
        out[unit.context.split(":")[1]] = entry.msgstr if _translated(entry) else unit.text
    return out


@dataclass
class UpdateReport:
    """What ``translations update`` found, catalogue by catalogue."""

    statuses: dict[str, CatalogueStatus] = field(default_factory=dict)
    written: list[str] = field(default_factory=list)


def update(root: Path, langs: list[str], only: list[str] | None = None) -> UpdateReport:
    """Refresh the catalogues of ``langs`` from the English solution notebooks in ``root``
    (created where missing), and report each one's state (the checks' catalogues, which are
    the package's, not the course folder's: :func:`.translate_checks.update`)."""
    import nbformat

    from .build import solution_paths

    report = UpdateReport()
    for lang in langs:
        jobs = [(catalogue_path(root, lang), course_units())]
        for path in solution_paths(root, only):
            units = notebook_units(nbformat.read(path, as_version=4), f"solutions/{path.name}")
            jobs.append((catalogue_path(root, lang, path), units))
        for po_path, units in jobs:
            old = po_path.read_text(encoding="utf-8") if po_path.exists() else None
            po = update_catalogue(read_catalogue(po_path), units)
            if str(po) + "\n" != old:
                write_catalogue(po, po_path)
                report.written.append(str(po_path))
            report.statuses[po_path.relative_to(root / TRANSLATIONS).as_posix()] = catalogue_status(
                po, units
            )
    return report
