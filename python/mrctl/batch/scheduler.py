"""The address of a Dask scheduler, checked before any wait, and its TLS security.

A study sent to a scheduler runs on its workers and its results come back pickled:
**use only schedulers you trust** (your own cluster). Over ``tcp://`` the traffic is
in the clear; ``tls://`` encrypts and authenticates it with certificates, given as a
``distributed.Security`` object (``security=`` of `mrctl.batch.run_study`) or on the
command line (``mrctl batch --scheduler tls://host:8786 --tls-ca-file ca.pem
--tls-cert cert.pem --tls-key key.pem``).

`check_address` refuses a malformed address at once (a port that is not a number in
1-65535, an unknown scheme, no host) instead of after the connection timeout.
"""

from __future__ import annotations

import os
from typing import Any
from urllib.parse import urlsplit

from .._files import regular_file
from ..exceptions import SettingError

__all__ = ["SCHEMES", "check_address", "tls_security"]

#: Dask's communication schemes.
SCHEMES = ("tcp", "tls", "inproc", "ucx", "ws", "wss")


def check_address(address: Any, argument: str = "scheduler") -> str:
    """``address`` (``"tcp://host:8786"``, ``"tls://host:8786"``, ``"host:8786"``) if it
    is well formed, else a `SettingError` naming ``argument``.

    Examples
    --------
    >>> check_address("tcp://127.0.0.1:8786")
    'tcp://127.0.0.1:8786'
    >>> check_address("tcp://localhost:99999")  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    mrctl.exceptions.SettingError: argument `scheduler` = 'tcp://localhost:99999': the port must ...
    """
    def bad(why: str) -> SettingError:
        return SettingError(f"argument `{argument}` = {address!r}: {why}", argument=argument,
                            value=address)

    if not isinstance(address, str) or not address.strip():
        raise bad("a scheduler address is a string such as 'tcp://host:8786'")
    text = address.strip()
    if any(c.isspace() or not c.isprintable() for c in text):
        raise bad("an address holds no spaces or control characters")
    scheme, sep, _ = text.partition("://")
    if not sep:
        scheme, text = "tcp", f"tcp://{text}"
    if scheme not in SCHEMES:
        raise bad(f"unknown scheme {scheme!r} (one of {', '.join(SCHEMES)})")
    if scheme == "inproc":
        return address
    parts = urlsplit(text)
    try:
        port = parts.port
    except ValueError:
        raise bad("the port must be an integer in 1-65535") from None
    if port == 0 or (port is None and parts.netloc.endswith(":")):
        raise bad("the port must be an integer in 1-65535")
    if not parts.hostname:
        raise bad("no host: write e.g. 'tcp://host:8786'")
    if parts.path not in ("", "/") or parts.query or parts.fragment:
        raise bad("an address is scheme://host:port, with nothing after the port")
    return address


def tls_security(ca_file: str | os.PathLike[str] | None, cert: str | os.PathLike[str] | None,
                 key: str | os.PathLike[str] | None) -> Any:
    """A ``distributed.Security`` requiring encryption, from certificate files (each a
    regular file), or None if none is given.

    Raises
    ------
    SettingError
        ``cert`` without ``ca_file`` or the reverse, or Dask not installed.
    FileMissingError, NotARegularFileError
        A certificate file that is missing or not a regular file.
    """
    if ca_file is None and cert is None and key is None:
        return None
    if ca_file is None or cert is None:
        raise SettingError("TLS needs the CA file and the client certificate (--tls-ca-file "
                           "and --tls-cert; --tls-key if the key is a separate file)",
                           argument="security")
    files = {name: regular_file(p, argument=name, what="TLS file", size_limit=True)
             for name, p in (("tls_ca_file", ca_file), ("tls_cert", cert), ("tls_key", key))
             if p is not None}
    try:
        from distributed.security import Security
    except ImportError:  # pragma: no cover - dask is a declared extra
        raise SettingError("Dask is not installed: pip install 'mrctl[dask]'",
                           argument="security") from None
    return Security(tls_ca_file=files["tls_ca_file"], tls_client_cert=files["tls_cert"],
                    tls_client_key=files.get("tls_key"), require_encryption=True)
