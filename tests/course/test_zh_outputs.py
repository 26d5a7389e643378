"""What the Chinese notebooks print is Chinese: no printed label of the course's code is left
English (every literal that is printed or drawn is offered for translation: tests of
``translate`` in ``test_translations.py``), only the texts of the libraries, which stay English
as their ``ValueError`` messages do."""

import ast
import re
from pathlib import Path

import nbformat
import pytest

from slamcourse.course import files, translate

ROOT = Path(__file__).resolve().parents[2]
SOLUTIONS = sorted((ROOT / "notebooks" / "solutions").glob("[0-9][0-9]_*.ipynb"))
#: An English sentence: three words or more in a row, one of them a word no formula or name is.
SENTENCE = re.compile(
    r"\b[A-Za-z]{2,}(?:,? [A-Za-z]{2,}){2,}\b",
)
FUNCTION_WORDS = {"the", "of", "is", "are", "and", "not", "to", "in", "by", "was", "with", "for"}
FUNCTION_WORDS |= {"at", "no", "as", "be", "from", "or", "per", "it", "has", "so", "one", "all"}
#: The lines of a cell's output that are a library's own text, English by design (the core's
#: ValueErrors and warnings, numpy's errors, the calculator's text, a data file): cell id ->
#: (a pattern of those lines, what they are). The cell's other lines are the course's.
LIBRARY_TEXT = {
    "02_rotation_matrices_and_transforms": {"b204bc8c": (r"\s", "the core's ValueError messages")},
    "04_euler_angles_gimbal_lock": {
        "0af1ebc4": (r"GimbalLockWarning: |\s", "the core's GimbalLockWarning")
    },
    "06_practice_numpy": {
        "af906c18": (r"ValueError: |\s", "numpy's ValueError"),
        "a643aaf3": (r".*LinAlgError: |\s", "numpy's and scipy's LinAlgError"),
        "5f501b7a": (r"#", "the header of the sample trajectory file"),
    },
    "07_summary_conversions": {
        "20710737": (r"", "the core calculator's text (slamcourse.calculator.format_text)"),
        "855a992d": (r"gimbal lock: |\s", "the core calculator's notes and refusals"),
    },
}


def _text_outputs(cell, library: dict | None = None) -> str:
    """The text the cell shows, without the lines of a library's text (:data:`LIBRARY_TEXT`)."""
    texts = []
    for output in cell.get("outputs", []):
        if output.output_type == "stream":
            texts.append(output.text)
        else:
            texts += [output.get("data", {}).get(k, "") for k in ("text/plain", "text/html")]
    lines = re.sub(r"<[^>]+>", " ", "\n".join(texts)).splitlines()
    pattern = (library or {}).get(cell.id, (None,))[0]
    return "\n".join(x for x in lines if pattern is None or not re.match(pattern, x))


def _chinese(path: Path, solutions: bool):
    folder = ROOT / "notebooks" / "zh" / ("solutions" if solutions else "")
    return nbformat.read(folder / path.name, as_version=4)


def english_sentences(text: str) -> list[str]:
    return [
        m.group(0)
        for m in SENTENCE.finditer(text)
        if FUNCTION_WORDS & set(m.group(0).lower().replace(",", "").split())
    ]


def test_the_sentence_detector_finds_english_and_not_formulas():
    assert english_sentences("slerp 总转角 72.4°，Euler angles interpolated in the world") == [
        "Euler angles interpolated in the world"
    ]
    assert english_sentences("(R11, R21) == cos(theta) (cos psi, sin psi)： True，Rz Ry Rx") == []


@pytest.mark.parametrize("solutions", [True, False], ids=["solutions", "student"])
@pytest.mark.parametrize("path", SOLUTIONS, ids=[p.stem[:2] for p in SOLUTIONS])
def test_chinese_notebooks_print_no_english_sentence(path, solutions):
    library = LIBRARY_TEXT.get(path.stem, {})
    found = {
        cell.id: said
        for cell in _chinese(path, solutions).cells
        if cell.cell_type == "code" and (said := english_sentences(_text_outputs(cell, library)))
    }
    assert found == {}


@pytest.mark.parametrize("path", SOLUTIONS, ids=[p.stem[:2] for p in SOLUTIONS])
def test_no_translated_label_shows_its_english_in_the_chinese_outputs(path):
    """Each printed phrase the catalogue translates is printed in Chinese (a unit that the
    pipeline no longer replaced, or a label built from one, would show its English)."""
    english = nbformat.read(path, as_version=4)
    po = translate.read_catalogue(files.catalogue_path(ROOT / "notebooks", "zh", path))
    entries = translate._entries(po)
    library = LIBRARY_TEXT.get(path.stem, {})
    shown = "\n".join(_text_outputs(c, library) for c in _chinese(path, True).cells)
    left = []
    for _, unit in translate.notebook_units(english, path.name):
        entry = entries[unit.context, unit.text]
        if unit.kind != "string" or entry.msgstr == unit.text:
            continue
        words, chinese = (
            translate._literal_words(ast.parse(f"(\n{text}\n)", mode="eval").body).strip()
            for text in (unit.text, entry.msgstr)
        )
        if words != chinese and " " in words and translate._WORD.search(words) and words in shown:
            left.append(words)
    assert left == []


#: A number an output shows: computed values have a decimal point, an exponent or two digits
#: (a one-digit integer may be prose: "rounding to 2 decimals" is "两位小数" in Chinese).
NUMBER = re.compile(r"[-+]?\d+(?:\.\d+)?(?:e[-+]?\d+)?")


def _numbers(cell) -> list[str]:
    """The numbers of what nbval compares: the streams and ``text/plain``."""
    shown = [o.text if o.output_type == "stream" else "" for o in cell.get("outputs", [])]
    shown += [o.get("data", {}).get("text/plain", "") for o in cell.get("outputs", [])]
    return sorted(
        n
        for n in NUMBER.findall("\n".join(shown))
        if len(n.lstrip("+-")) > 1 or not n.lstrip("+-").isdigit()
    )


@pytest.mark.parametrize("path", SOLUTIONS, ids=[p.stem[:2] for p in SOLUTIONS])
def test_the_chinese_notebooks_print_the_numbers_of_the_english_ones(path):
    """The translated code computes what the English code computes: every cell whose output
    nbval compares shows the same numbers in both languages (a translated label that the code
    looked up, or a changed format, would change them or stop the cell)."""
    chinese = {cell.id: cell for cell in _chinese(path, True).cells}
    differ = [
        cell.id
        for cell in nbformat.read(path, as_version=4).cells
        if cell.cell_type == "code"
        and "nbval-ignore-output" not in cell.metadata.get("tags", [])
        and _numbers(cell) != _numbers(chinese[cell.id])
    ]
    assert differ == []
