"""``python3 -m flexarm.sweep SPEC -o DIR [--scheduler tcp://HOST:PORT]``, and :func:`flexarm.sweep`.

The implementation is in :mod:`flexarm._sweep`. This module is also callable, so that
``flexarm.sweep(spec, ...)`` is the function whether or not ``flexarm.sweep`` was imported as a
module.
"""

import sys
import types

from ._sweep import DEFAULT_CHUNK, main, run_chunk, run_sweep, sweep  # noqa: F401


class _CallableModule(types.ModuleType):
    def __call__(self, *args, **kwargs):
        return sweep(*args, **kwargs)


sys.modules[__name__].__class__ = _CallableModule

if __name__ == "__main__":
    sys.exit(main())
