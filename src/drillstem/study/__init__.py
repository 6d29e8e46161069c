"""Studies built on the analyses: verification suite, sweeps along the well, parameter grids.

The package is callable for backward compatibility: ``drillstem.study(...)`` was the parameter
study function, now ``drillstem.parameter_study``; calling the package warns and forwards.
"""

import sys
import types
import warnings


class _CallableStudyPackage(types.ModuleType):
    """The ``drillstem.study`` package, callable as the deprecated ``drillstem.study()``."""

    def __call__(self, *args, **kwargs):
        warnings.warn(
            "drillstem.study(...) is deprecated; use drillstem.parameter_study(...) "
            "(drillstem.study is the subpackage of studies)",
            DeprecationWarning,
            stacklevel=2,
        )
        from .vary import parameter_study

        return parameter_study(*args, **kwargs)


sys.modules[__name__].__class__ = _CallableStudyPackage
