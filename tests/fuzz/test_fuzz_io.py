"""Fuzz `mrctl.io.load` with hostile result files: the shipped format-1 files truncated,
with bytes flipped, or rewritten with attributes and variables dropped, replaced by junk
or reshaped. Every outcome is a result or an ``mrctl.exceptions`` error
(`ResultFileError`, `SizeLimitError`, `FileAccessError`), never a builtin exception."""

from __future__ import annotations

import json
import os
import pathlib
import tempfile

import numpy as np
import pytest
from fuzzkit import clean, fuzz
from hypothesis import strategies as st

from mrctl import io

xr = pytest.importorskip("xarray")
pytest.importorskip("h5netcdf")

DATA = pathlib.Path(__file__).resolve().parents[1] / "data"
FILES = {name: (DATA / f"{name}_format_v1.nc").read_bytes() for name in ("result", "study")}
DATASETS = {name: io.read_dataset(DATA / f"{name}_format_v1.nc") for name in FILES}

ATTR_JUNK = st.sampled_from([
    "", "x", "{", "[]", "{}", "null", "1e999", json.dumps([1, 2]), json.dumps({"a": [1]}),
    json.dumps(["J1", "nope"]), 0, -1, 2**62, 1.5, float("nan"), np.array([1, 2]),
    np.array([1.0]), "mrctl.SimulationResult", "mrctl.StudyResult", "mrctl.Other", 99, "1"])
VAR_JUNK = st.sampled_from(["scalar", "short", "long", "1d", "3d", "strings", "nan", "bool",
                            "empty"])


def _replacement(var: xr.Variable, kind: str) -> xr.Variable:
    a = np.asarray(var.values)
    flat = a.reshape(-1) if a.size else np.zeros(1)
    if kind == "scalar":
        return xr.Variable((), np.float64(1.0))
    if kind == "short":
        return xr.Variable((f"{kind}_d",), flat[: max(flat.size // 2, 1)].astype(np.float64))
    if kind == "long":
        return xr.Variable((f"{kind}_d",), np.concatenate([flat, flat]).astype(np.float64))
    if kind == "1d":
        return xr.Variable((f"{kind}_d",), flat.astype(np.float64))
    if kind == "3d":
        return xr.Variable(("a3", "b3", "c3"), np.zeros((2, 1, 3)))
    if kind == "strings":
        return xr.Variable((f"{kind}_d",), np.array(["a", "bc"]))
    if kind == "nan":
        b = a.astype(np.float64) if a.dtype.kind in "fiub" else np.zeros(a.shape)
        return xr.Variable(var.dims, np.full_like(b, np.nan))
    if kind == "bool":
        return xr.Variable(var.dims, np.zeros(a.shape, dtype=bool))
    return xr.Variable((f"{kind}_d",), np.zeros(0))


@st.composite
def rewritten(draw):
    """A format-1 dataset with 1-4 mutations: an attribute dropped or replaced, a
    variable dropped or replaced by junk of another shape or type."""
    ds = DATASETS[draw(st.sampled_from(sorted(DATASETS)))].copy(deep=True)
    for _ in range(draw(st.integers(1, 4))):
        op = draw(st.sampled_from(["attr", "attr", "drop-attr", "var", "var", "drop-var"]))
        if op in ("attr", "drop-attr") and ds.attrs:
            key = draw(st.sampled_from(sorted(ds.attrs)))
            if op == "drop-attr":
                del ds.attrs[key]
            else:
                ds.attrs[key] = draw(ATTR_JUNK)
        else:
            names = sorted(n for n in ds.variables if n not in ds.coords)
            if not names:
                continue
            name = draw(st.sampled_from(names))
            if op == "drop-var":
                ds = ds.drop_vars(name)
            else:
                try:
                    new = _replacement(ds[name].variable, draw(VAR_JUNK))
                    ds = ds.drop_vars(name).assign({name: new})
                except ValueError:  # a string variable as floats, or a dimension's size
                    continue        # clash: xarray refuses it, not a file one can write
    return ds


def _load(data: bytes) -> object:
    fd, path = tempfile.mkstemp(suffix=".nc")
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
        return clean(io.load, path)
    finally:
        os.unlink(path)


@fuzz(name=st.sampled_from(sorted(FILES)), cut=st.floats(0.0, 1.0, exclude_max=True))
def test_truncated_file(name, cut):
    data = FILES[name]
    _load(data[: int(cut * len(data))])


@fuzz(name=st.sampled_from(sorted(FILES)),
      flips=st.lists(st.tuples(st.floats(0.0, 1.0, exclude_max=True), st.integers(1, 255)),
                     min_size=1, max_size=8))
def test_flipped_bytes(name, flips):
    data = bytearray(FILES[name])
    for where, mask in flips:
        data[int(where * len(data))] ^= mask
    _load(bytes(data))


@fuzz(ds=rewritten(), cost=3)
def test_rewritten_file(ds):
    fd, path = tempfile.mkstemp(suffix=".nc")
    os.close(fd)
    try:
        try:
            ds.to_netcdf(path, engine="h5netcdf")
        except (ValueError, TypeError):  # xarray refuses to write this junk: nothing to read
            return
        clean(io.load, path)
    finally:
        os.unlink(path)
