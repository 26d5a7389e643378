"""The figures and interactive views of the course: matplotlib helpers (:mod:`~.plot`), the
slider views (:mod:`~.widgets`), the gimbal of notebook 04 (:mod:`~.gimbal`), the pose viewer of
notebook 06 (:mod:`~.pose_viewer`) and the conversion calculator of notebook 07
(:mod:`~.calculator`). They import matplotlib and ipywidgets only inside the functions that draw,
and :mod:`slamcourse` itself never imports them.
"""
