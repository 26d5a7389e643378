"""The course tooling: the command line (:mod:`~slamcourse.course.cli`), the build of the
notebooks, the static site, the student's work folder, the first cell of every notebook, the
environment check and the grader of a class's notebooks. Not needed to use the maths of
:mod:`slamcourse`.
"""
