"""The one speed mechanism of slamcourse: element-wise kernels run over cache-sized blocks.

Every conversion is written once, as a *kernel*: plain numpy ufunc arithmetic on arrays of shape
``(n, ...)`` that reads like the formula on the slide. :func:`blockwise` broadcasts the inputs
over their leading (batch) axes, flattens them to rows, and feeds the kernel ``BLOCK_ROWS`` rows
at a time, so that the temporaries of a long formula stay in the CPU cache instead of streaming
through main memory once per operation. The results are written into preallocated outputs, so a
conversion of N rotations needs little more memory than its input and output.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence

import numpy as np

#: Rows per block. About 8k rows keeps a kernel's temporaries (a few dozen arrays of n floats)
#: within a typical 1-2 MiB L2 cache; measured in ``benchmarks/bench_rotations.py``.
BLOCK_ROWS = 8192


def blockwise(
    kernel: Callable[..., np.ndarray | tuple[np.ndarray, ...]],
    inputs: Sequence[tuple[np.ndarray, int]],
    out_trailing: tuple[int, ...] | Sequence[tuple[int, ...]],
):
    """Evaluate ``kernel`` over broadcast inputs, block by block.

    Parameters
    ----------
    kernel : callable
        ``kernel(*rows)`` takes one array of shape ``(n, *trailing_i)`` per input and returns one
        array (or a tuple of arrays) of shape ``(n, *out_trailing_j)``.
    inputs : sequence of (array, int)
        Each input with the number of its trailing (non-batch) axes, e.g. ``(R, 2)`` for
        matrices, ``(v, 1)`` for vectors, ``(angle, 0)`` for scalars. Leading axes broadcast.
    out_trailing : tuple of int, or sequence of them
        The trailing shape of the output, or one per output when the kernel returns a tuple.

    Returns
    -------
    numpy.ndarray or tuple of numpy.ndarray
        Arrays of shape ``batch + out_trailing``; a 0-d result is returned as a numpy scalar.
    """
    single = len(out_trailing) == 0 or isinstance(out_trailing[0], int)
    outs_trailing = [tuple(out_trailing)] if single else [tuple(t) for t in out_trailing]

    batches = [a.shape[: a.ndim - k] for a, k in inputs]
    same = all(b == batches[0] for b in batches)
    batch = batches[0] if same else np.broadcast_shapes(*batches)
    n = math.prod(batch)
    rows = [
        (a if same else np.broadcast_to(a, batch + a.shape[a.ndim - k :])).reshape(
            (n,) + a.shape[a.ndim - k :]
        )
        for a, k in inputs
    ]
    if n <= BLOCK_ROWS:  # one block: the kernel's own results are the outputs
        outs = kernel(*rows)
        outs = [np.ascontiguousarray(o) for o in ((outs,) if single else outs)]
    else:
        outs = [np.empty((n,) + t) for t in outs_trailing]
        for start in range(0, n, BLOCK_ROWS):
            stop = min(start + BLOCK_ROWS, n)
            results = kernel(*(r[start:stop] for r in rows))
            for out, res in zip(outs, (results,) if single else results, strict=True):
                out[start:stop] = res
    shaped = tuple(o.reshape(batch + t)[()] for o, t in zip(outs, outs_trailing, strict=True))
    return shaped[0] if single else shaped
