"""Course data files are found from any working directory."""

from pathlib import Path

import pytest

from slamcourse.course.notebook import data_path

NOTEBOOKS = Path(__file__).resolve().parents[2] / "notebooks"


def test_found_from_the_notebook_folders_as_a_relative_path(monkeypatch):
    monkeypatch.chdir(NOTEBOOKS)
    assert data_path("sample_trajectory.txt") == Path("data", "sample_trajectory.txt")
    monkeypatch.chdir(NOTEBOOKS / "solutions")
    assert data_path("sample_trajectory.txt") == Path("..", "data", "sample_trajectory.txt")


def test_a_work_folder_copy_comes_first(tmp_path, monkeypatch):
    (tmp_path / "data").mkdir()
    (tmp_path / "data" / "sample_trajectory.txt").write_text("# my own copy\n")
    monkeypatch.chdir(tmp_path)
    assert data_path("sample_trajectory.txt").read_text() == "# my own copy\n"


def test_found_from_any_other_folder(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    found = data_path("sample_trajectory.txt")
    assert found.resolve() == (NOTEBOOKS / "data" / "sample_trajectory.txt").resolve()


def test_a_missing_file_names_every_folder_searched(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    with pytest.raises(FileNotFoundError, match=r"'nothing\.txt' not found in data, .*notebooks"):
        data_path("nothing.txt")
