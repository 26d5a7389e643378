"""The course tooling: commands a teacher or an author runs on the notebooks."""
