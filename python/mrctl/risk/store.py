"""`RunStore`: the finished runs of a study in a folder of Parquet files, so a study that
is stopped resumes where it was.

Each finished chunk of runs becomes one file, written under a temporary name and renamed
into place (`os.replace`, atomic on POSIX and Windows): a run killed at any instant leaves
either the whole file or none, never half of one. A file ``study.json`` holds the study's
fingerprint (structure, dampers, settings, IM); a folder of another study is refused.
"""

from __future__ import annotations

import hashlib
import json
import os
import uuid
from collections.abc import Iterable
from pathlib import Path
from typing import TYPE_CHECKING, Any

from ..exceptions import ParameterError, SettingError

if TYPE_CHECKING:
    import pandas as pd

__all__ = ["RunStore", "run_key", "fingerprint"]

_PART = "part-"


def run_key(controller: str, record: str, level: float) -> str:
    """The identity of one run: controller, record and IM level (exact float repr).

    Examples
    --------
    >>> run_key("passive-on", "FF01a", 0.1)
    'passive-on|FF01a|0.1'
    """
    return f"{controller}|{record}|{float(level)!r}"


def fingerprint(description: dict[str, Any]) -> str:
    """SHA-256 of a JSON description of the study (sorted keys).

    Examples
    --------
    >>> len(fingerprint({"a": 1}))
    64
    """
    text = json.dumps(description, sort_keys=True, default=repr)
    return hashlib.sha256(text.encode()).hexdigest()


class RunStore:
    """A folder of Parquet parts, one per finished chunk of runs.

    Parameters
    ----------
    folder : path-like
        Created if missing.
    description : dict
        What the study is (JSON-serializable); its fingerprint must match the folder's.

    Raises
    ------
    SettingError
        The folder holds another study, or cannot be written; Parquet needs pyarrow.

    Examples
    --------
    >>> import tempfile
    >>> store = RunStore(tempfile.mkdtemp(), {"study": "toy"})
    >>> store.write([{"key": "a|b|0.1", "x": 1.0}])
    >>> sorted(store.keys())
    ['a|b|0.1']
    """

    def __init__(self, folder: str | os.PathLike[str], description: dict[str, Any]) -> None:
        try:
            import pyarrow  # noqa: F401
        except ImportError:  # pragma: no cover - pyarrow is a declared extra
            raise SettingError("a resumable study needs pyarrow: pip install 'mrctl[dask]'",
                               argument="store") from None
        self.folder = Path(folder)
        self.fingerprint = fingerprint(description)
        try:
            self.folder.mkdir(parents=True, exist_ok=True)
        except OSError as e:
            raise SettingError(f"argument `store`: cannot create {self.folder}: {e}",
                               argument="store") from None
        meta = self.folder / "study.json"
        if meta.exists():
            try:
                old = json.loads(meta.read_text("utf-8")).get("fingerprint")
            except (OSError, ValueError):
                old = None
            if old != self.fingerprint:
                raise SettingError(
                    f"argument `store`: {self.folder} holds the runs of another study (its "
                    "structure, dampers, settings or intensity measure differ); use another "
                    "folder", argument="store")
        else:
            self._atomic(meta, json.dumps({"fingerprint": self.fingerprint,
                                           "description": description}, sort_keys=True,
                                          default=repr, indent=1).encode())

    def _atomic(self, path: Path, data: bytes) -> None:
        tmp = path.with_name(f".{path.name}.{uuid.uuid4().hex}.tmp")
        with open(tmp, "wb") as fh:
            fh.write(data)
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)

    def parts(self) -> list[Path]:
        """The finished part files, sorted by name."""
        return sorted(p for p in self.folder.glob(f"{_PART}*.parquet"))

    def frame(self) -> pd.DataFrame:
        """Every stored run, one row each (later copies of a key dropped)."""
        import pandas as pd

        parts = [pd.read_parquet(p) for p in self.parts()]
        if not parts:
            return pd.DataFrame()
        df = pd.concat(parts, ignore_index=True)
        return df.drop_duplicates("key", keep="first").reset_index(drop=True)

    def keys(self) -> set[str]:
        """Keys (`run_key`) of the stored runs."""
        df = self.frame()
        return set(df["key"]) if len(df) else set()

    def write(self, rows: Iterable[dict[str, Any]]) -> None:
        """Store a finished chunk of runs as one new part file (atomically)."""
        import io

        import pandas as pd

        df = pd.DataFrame(list(rows))
        if df.empty:
            return
        if "key" not in df.columns:
            raise ParameterError("each row needs a `key`", argument="rows")
        buf = io.BytesIO()
        df.to_parquet(buf, index=False)
        name = f"{_PART}{len(self.parts()):06d}-{uuid.uuid4().hex[:12]}.parquet"
        self._atomic(self.folder / name, buf.getvalue())
