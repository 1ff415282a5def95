#!/usr/bin/env bash
# Install what the tests need (Debian's BLAS/LAPACK for openseespy, Debian's chromium and
# chromium-driver for the browser test of the docs site, the package with its test and
# docs extras, built from source by maturin) and run every check: ruff and mypy, rustfmt,
# clippy, the Rust tests of mr_core, the docs site (warnings are errors, local links and
# anchors checked, no network) and the pytest suite in two processes (pytest-xdist; it fails on
# "no tests ran", exit 5).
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

# Each stage prints its wall time ("== stage: N s"), so CI shows where the time goes.
# MRCTL_TEST_WORKERS: pytest-xdist workers (default 2, the CI machine's cores; 0 = serial).
WORKERS="${MRCTL_TEST_WORKERS:-2}"
# One BLAS thread per process: with two processes on two cores, OpenBLAS's own threads
# only oversubscribe the cores (its idle threads spin).
export OPENBLAS_NUM_THREADS="${OPENBLAS_NUM_THREADS:-1}" OMP_NUM_THREADS="${OMP_NUM_THREADS:-1}"
stage() {
    local name="$1" t0
    shift
    t0=$(date +%s)
    "$@"
    echo "== $name: $(( $(date +%s) - t0 )) s"
}

stage "pip install .[test,docs]" \
    python3 -m pip install --quiet --disable-pip-version-check ".[test,docs]"
# Python lint and types ([tool.ruff], [tool.mypy] of pyproject.toml); mypy keeps its
# cache in .mypy_cache (a clean clone checks from cold).
stage "ruff" python3 -m ruff check --no-cache .
stage "mypy" python3 -m mypy
stage "cargo fmt" cargo fmt --all --check
stage "cargo clippy" cargo clippy --workspace --all-targets --quiet -- -D warnings
stage "cargo test" cargo test -p mr_core --quiet
# The gallery's examples run in $WORKERS processes (sphinx-gallery's `parallel`). The
# site is built afresh (pages left by an older build would fail the link check); the
# executed gallery (docs/auto_examples, its cache) is kept.
rm -rf docs/_build/html docs/_build/doctrees
stage "docs (sphinx, executed gallery)" env MRCTL_DOCS_JOBS="$WORKERS" \
    python3 -m sphinx -W --keep-going -q -b html docs docs/_build/html
stage "docs links" python3 docs/_ext/check_links.py docs/_build/html
# --dist loadfile: a file's tests stay in one worker, so its module-scoped fixtures (LMI
# designs, fitted models, simulated runs) are computed once, not once per worker.
XDIST=(-p no:xdist)
if [ "$WORKERS" -gt 0 ]; then XDIST=(-n "$WORKERS" --dist loadfile); fi
stage "pytest" python3 -m pytest -q "${XDIST[@]}" --durations=30
