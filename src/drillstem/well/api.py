"""Public entry points of the well package: each takes a path, a mapping or a ``Case``."""

from __future__ import annotations

from ..case.loader import load_case
from ..case.model import Case
from . import broomstick as _broomstick
from . import torque_drag as _torque_drag
from .survey_io import path_or_vertical
from .trajectory import Trajectory


def survey(case: Case | dict | str) -> Trajectory:
    """The well path of a case (vertical to the bit without a survey): to_dict(), plot()."""
    return path_or_vertical(load_case(case))


def torque_drag(case: Case | dict | str, operations=_torque_drag.OPERATIONS):
    """Torque and drag of each operation at the case's bit depth: to_dict(), to_frame(), plot()."""
    return _torque_drag.torque_drag(load_case(case), operations)


def broomstick(case: Case | dict | str, depths, operations=_torque_drag.OPERATIONS):
    """Hook load and surface torque against bit depth (MD, m): to_dict(), to_frame(), plot()."""
    return _broomstick.broomstick(load_case(case), depths, operations)
