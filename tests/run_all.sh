#!/usr/bin/env bash
# Install what the tests need (Debian's BLAS/LAPACK for openseespy, Debian's chromium and
# chromium-driver for the browser test of the docs site, the package with its test and
# docs extras, built from source by maturin) and run every check: rustfmt, clippy, the
# Rust tests of mr_core, the docs site (warnings are errors, local links and anchors
# checked, no network) and the pytest suite (which fails on "no tests ran", exit 5).
set -euo pipefail
cd "$(dirname "$0")/.."

APT=()
if ! ldconfig -p | grep -q 'liblapack.so.3' || ! ldconfig -p | grep -q 'libblas.so.3'; then
    APT+=(libblas3 liblapack3)
fi
command -v chromium >/dev/null || APT+=(chromium)
command -v chromedriver >/dev/null || APT+=(chromium-driver)
if [ "${#APT[@]}" -gt 0 ]; then
    SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO="sudo"
    $SUDO apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${APT[@]}"
fi

python3 -m pip install --quiet --disable-pip-version-check ".[test,docs]"

cargo fmt --all --check
cargo clippy --workspace --all-targets --quiet -- -D warnings
cargo test -p mr_core --quiet
python3 -m sphinx -W --keep-going -q -b html docs docs/_build/html
python3 docs/_ext/check_links.py docs/_build/html
python3 -m pytest -q
