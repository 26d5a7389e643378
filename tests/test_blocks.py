"""The kernel mechanism itself (slamcourse._blocks): one row as floats, blocks as arrays."""

from __future__ import annotations

import math

import numpy as np
import pytest

from slamcourse import _blocks
from slamcourse._blocks import BLOCK_ROWS, blockwise, reciprocal, selection, where

SPECIAL = np.array([0.0, -0.0, np.inf, -np.inf, np.nan, 5e-324, -1.5, 1e308])


def _same_bits(a, b):
    a, b = np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)
    assert a.shape == b.shape
    np.testing.assert_array_equal(a.view(np.int64), b.view(np.int64))


@pytest.mark.parametrize("n", [1, 7, BLOCK_ROWS - 1, BLOCK_ROWS, 3 * BLOCK_ROWS])
@pytest.mark.parametrize("kind", ["mixed", "nowhere", "everywhere"])
def test_where_selects_the_bits_numpy_where_selects(n, kind, rng):
    condition = {
        "mixed": rng.random(n) < 0.5,
        "nowhere": np.zeros(n, bool),
        "everywhere": np.ones(n, bool),
    }[kind]
    a = np.concatenate([SPECIAL, rng.normal(size=n)])[:n]
    b = np.concatenate([SPECIAL[::-1], rng.normal(size=n)])[:n]
    select = selection(condition)  # one selection, used on several pairs as the kernels do
    for x, y in [(a, b), (a, 2.0), (-0.0, b), (np.float64(3.0), b)]:
        _same_bits(where(condition, x, y), np.where(condition, x, y))
        _same_bits(select(x, y), np.where(condition, x, y))


def test_where_on_floats_is_a_conditional_expression():
    assert where(True, 1.0, 2.0) == 1.0 and where(False, 1.0, 2.0) == 2.0
    assert selection(True)(1.0, 2.0) == 1.0 and selection(False)(1.0, 2.0) == 2.0
    assert math.copysign(1.0, where(True, -0.0, 0.0)) == -1.0


def test_reciprocal_of_zero_is_infinite_for_a_float_as_for_an_array():
    assert reciprocal(0.0) == math.inf and reciprocal(-0.0) == -math.inf
    with np.errstate(divide="ignore"):
        _same_bits(reciprocal(np.array([0.0, -0.0, 4.0])), [math.inf, -math.inf, 0.25])
    assert reciprocal(4.0) == 0.25


def _kernel(v, s):
    """A kernel with a matrix result and a scalar result, as the conversions write them."""
    x, y, z = v
    return [[x * s, y], [z, where(x < y, x, y)]], x + y + z


@pytest.mark.parametrize("block_rows", [1, 3, 8192])
def test_blockwise_one_row_and_blocks_agree(block_rows, monkeypatch, rng):
    monkeypatch.setattr(_blocks, "BLOCK_ROWS", block_rows)
    v, s = rng.normal(size=(2, 5, 3)), rng.normal(size=5)
    M, total = blockwise(_kernel, [(v, 1), (s, 0)], [(2, 2), ()])
    assert M.shape == (2, 5, 2, 2) and total.shape == (2, 5)
    assert M.flags.c_contiguous
    for i in range(2):
        for j in range(5):
            one_M, one_total = blockwise(_kernel, [(v[i, j], 1), (s[j], 0)], [(2, 2), ()])
            assert one_M.shape == (2, 2) and isinstance(one_total, np.float64)
            _same_bits(M[i, j], one_M)
            _same_bits(total[i, j], one_total)


def test_blockwise_keeps_a_batch_of_one_and_an_empty_batch(rng):
    v = rng.normal(size=(1, 3))
    M, total = blockwise(_kernel, [(v, 1), (np.array([2.0]), 0)], [(2, 2), ()])
    assert M.shape == (1, 2, 2) and total.shape == (1,)
    M, total = blockwise(_kernel, [(np.zeros((0, 3)), 1), (np.zeros(0), 0)], [(2, 2), ()])
    assert M.shape == (0, 2, 2) and total.shape == (0,)


def _kernel_with_a_constant(v):
    """A kernel whose vector result has a constant entry (a guard that holds in every row)."""
    x, y, z = v
    return [x * y, 2.0, where(z > 10.0, z, -z)], x - z


@pytest.mark.parametrize(
    "n", [_blocks.FEW_ROWS, _blocks.FEW_ROWS + 1, BLOCK_ROWS, 2 * BLOCK_ROWS + 3]
)
def test_both_ways_of_storing_give_the_rows_bits(n, rng):
    """Up to FEW_ROWS rows the entries go straight into their columns, beyond through the
    scratch array (and over several blocks, the last one short): the same bits either way."""
    v = rng.normal(size=(n, 3))
    u, d = blockwise(_kernel_with_a_constant, [(v, 1)], [(3,), ()])
    assert u.shape == (n, 3) and d.shape == (n,) and u.flags.c_contiguous
    _same_bits(u[:, 0], v[:, 0] * v[:, 1])
    _same_bits(u[:, 1], np.full(n, 2.0))
    _same_bits(u[:, 2], -v[:, 2])
    _same_bits(d, v[:, 0] - v[:, 2])
