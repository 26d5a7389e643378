"""The course tooling: the command line (:mod:`~slamcourse.course.cli`), the build of the
notebooks, the static site, the student's work folder, the first cell of every notebook and the
environment check. Not needed to use the maths of :mod:`slamcourse`.
"""
