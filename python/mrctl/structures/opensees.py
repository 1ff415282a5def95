"""`from_opensees`: a linear `Structure` from the openseespy model built in this process.

The matrices come from OpenSees itself: the ``GimmeMCK`` integrator makes the system
matrix ``A = m M + c C + k K``, which ``printA('-ret')`` returns with the
``FullGeneral`` system (Scott 2020, "Gimme all your damping, all your mass and stiffness
too", portwooddigital.com). Constraints are eliminated by the ``Transformation``
handler (``equalDOF``, ``rigidDiaphragm``, supports), so the system's DOFs are the
free, independent ones, and ``nodeDOFs`` maps each node to them.

The floor DOFs (one per floor node, direction ``dof``) are kept; every other DOF must
be massless and is condensed out statically (Guyan 1965, "Reduction of stiffness and
mass matrices", AIAA J. 3(2)):

.. math::

    \\Psi = \\begin{bmatrix} I \\\\ -K_{oo}^{-1} K_{of} \\end{bmatrix}, \\quad
    K_c = \\Psi^T K \\Psi = K_{ff} - K_{fo} K_{oo}^{-1} K_{of}, \\quad
    M_c = M_{ff}, \\quad C_c = \\Psi^T C \\Psi .

For massless condensed DOFs this is exact for ``M`` and ``K``. ``C_c`` is exact when the
damping does not act on the condensed DOFs (mass-proportional Rayleigh damping, or
damping elements between floor DOFs); stiffness-proportional damping on massless DOFs
gives them a first-order dynamics of their own, which a static condensation drops
(for Rayleigh damping ``Psi^T (alpha M + beta K) Psi = alpha M_c + beta K_c``, the
Rayleigh damping of the condensed model). Or give an mrctl damping specification
(`Rayleigh`, `ModalDamping`, `StoryDampers`) built on ``M_c``, ``K_c``.

**Limits.** The extraction is linear: the tangent matrices of the model at rest. A
yielding frame is represented by a linear extraction plus story springs
(`Structure.with_stories`, a shear-building idealization of its stories), or, for the
frame's own nonlinear elements, by co-simulation: OpenSees advances the frame and
mrctl's closed loop computes the damper forces through the engine's step API.
"""

from __future__ import annotations

import numbers
from collections.abc import Sequence
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..exceptions import ParameterError, ShapeError
from .damping import ModalDamping, Rayleigh, StoryDampers
from .structure import Structure

__all__ = ["from_opensees"]


def _ops() -> Any:  # the openseespy.opensees module (untyped)
    try:
        import openseespy.opensees as ops
    except ImportError:  # pragma: no cover - openseespy is a test dependency
        raise ParameterError("from_opensees needs openseespy (pip install openseespy)",
                             argument="openseespy") from None
    return ops


def _matrix(ops: Any, m: float, c: float, k: float) -> NDArray[np.float64]:
    """``m M + c C + k K`` of the free system, by a zero-length GimmeMCK step."""
    ops.integrator("GimmeMCK", float(m), float(c), float(k))
    ops.analysis("Transient")
    if ops.analyze(1, 0.0) != 0:
        raise ParameterError(
            "from_opensees: OpenSees could not form its system matrix (a mechanism: some "
            "DOF has no stiffness); check supports and constraints", argument="model")
    n = ops.systemSize()
    return np.array(ops.printA("-ret"), dtype=float).reshape(n, n)


def _displacements(ops: Any) -> NDArray[np.float64]:
    return np.array([v for tag in ops.getNodeTags() for v in ops.nodeDisp(tag)], dtype=float)


def _positional(ops: Any, raw: dict[int, list[int]]) -> dict[int, list[int]]:
    """Each node's equation number per DOF (1..ndf, -1 fixed).

    ``nodeDOFs`` of a node constrained by ``equalDOF`` (Transformation handler) lists
    its own free DOFs first and then its retained node's DOFs; a constrained DOF is
    given its retained DOF's equation here."""
    constrained = {int(n) for n in ops.getConstrainedNodes()}
    out = {tag: list(ids) for tag, ids in raw.items() if tag not in constrained}
    for tag in constrained:
        ids = raw[tag]
        refs: dict[int, tuple[int, int]] = {}
        for r in (int(x) for x in ops.getRetainedNodes(tag)):
            for a, b in zip(ops.getConstrainedDOFs(tag, r), ops.getRetainedDOFs(r, tag)):
                refs[int(a)] = (r, int(b))
        free = [d for d in range(1, len(ids) + 1) if d not in refs]
        pos = [-1] * len(ids)
        for i, d in enumerate(free):
            pos[d - 1] = ids[i]
        for d, (r, b) in refs.items():
            pos[d - 1] = out[r][b - 1] if r in out else raw[r][b - 1]
        out[tag] = pos
    return out


def _extract(ops: Any) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64],
                           dict[int, list[int]]]:
    """M, C, K of the whole free system and each node's equation numbers (-1: fixed or
    constrained away); the model's analysis objects are replaced, then wiped."""
    if np.any(_displacements(ops) != 0.0):
        raise ParameterError("from_opensees: the model is not at rest (some node is displaced); "
                             "extract the matrices before any analysis", argument="model")
    ops.wipeAnalysis()
    ops.system("FullGeneral")
    ops.numberer("Plain")
    ops.constraints("Transformation")
    ops.algorithm("Linear")
    try:
        K = _matrix(ops, 0.0, 0.0, 1.0)
        # M and C alone may be singular (massless DOFs, no damping) and the Linear step
        # would fail on them: form M + eps K and C + eps K (eps K ~ 1e-9 of the mass and
        # damping scales) and remove eps K exactly after.
        eps = 1e-9 / max(float(np.max(np.abs(np.diag(K)))), 1e-300)
        M = _matrix(ops, 1.0, 0.0, eps) - eps * K
        C = _matrix(ops, 0.0, 1.0, eps) - eps * K
        # What the subtraction leaves of eps K is rounding (< 1e-24 here): zero it.
        noise = 1e-12 * eps * float(np.max(np.abs(K)))
        M[np.abs(M) <= noise] = 0.0
        C[np.abs(C) <= noise] = 0.0
        equations = _positional(ops, {int(tag): [int(e) for e in ops.nodeDOFs(tag)]
                                      for tag in ops.getNodeTags()})
        moved = bool(np.any(_displacements(ops) != 0.0))
    finally:
        ops.wipeAnalysis()
    if moved:
        raise ParameterError(
            "from_opensees: the model has loads applied at t = 0 (a zero-length step "
            "displaced it); extract the matrices before defining load patterns",
            argument="model")
    return M, C, K, equations


def _equation(equations: dict[int, list[int]], node: Any, dof: int, what: str) -> int:
    if not (isinstance(node, numbers.Integral) and not isinstance(node, bool)):
        raise ParameterError(f"from_opensees: {what} {node!r} must be an integer node tag",
                             argument=what)
    if int(node) not in equations:
        raise ParameterError(f"from_opensees: {what} {node} is not a node of the model",
                             argument=what)
    dofs = equations[int(node)]
    if dof > len(dofs):
        raise ParameterError(f"from_opensees: node {node} has {len(dofs)} DOFs, no DOF {dof}",
                             argument="dof")
    return dofs[dof - 1]


def from_opensees(floor_nodes: Sequence[int], dof: int = 1, *,
                  dampers: Sequence[tuple[int, int]] = (),
                  damping: str | Rayleigh | ModalDamping | StoryDampers | None = "opensees",
                  floor_names: Sequence[str] | None = None, name: str = "opensees") -> Structure:
    r"""A linear `Structure` from the openseespy model built in this process.

    The floors' DOFs in direction ``dof`` are kept; every other free DOF must be
    massless and is condensed out statically (see the module's documentation for the
    method and its limits). Call it on a model at rest, before any analysis or load
    pattern: it replaces the model's analysis objects (``wipeAnalysis``) and takes a
    zero-length ``GimmeMCK`` step to form the matrices.

    Parameters
    ----------
    floor_nodes : sequence of int
        One node per floor, from the ground up (a floor whose nodes are tied by
        ``equalDOF`` / ``rigidDiaphragm`` is one DOF: give any of its nodes). Drifts
        (`Structure.drift_matrix`) take the floors as a chain in this order.
    dof : int
        The horizontal DOF of the floors (1-based, OpenSees' numbering: 1 is x).
    dampers : sequence of (int, int)
        Damper locations as node pairs ``(a, b)``: each a floor node (or a node tied to
        one in direction ``dof``) or a support (a node fixed in ``dof``, the ground).
        Elongation ``u_b - u_a``, as `Structure`'s floor pairs.
    damping : "opensees", Rayleigh, ModalDamping, StoryDampers or None
        ``"opensees"``: the model's own damping matrix (its ``rayleigh`` command),
        condensed; otherwise an mrctl specification built on the condensed ``M``, ``K``;
        ``None`` for no damping.
    floor_names, name
        As in `Structure`; floors are called ``"node <tag>"`` by default.

    Returns
    -------
    Structure
        In relative coordinates, ``L_s = 1`` (uniform excitation in ``dof``).

    Raises
    ------
    ParameterError
        If a node is not in the model, a floor node is fixed in ``dof`` or shares its
        DOF with another floor, a DOF outside the floors has mass, the condensed DOFs
        form a mechanism, a damper node is neither a floor nor a support, the model is
        not at rest, or ``damping`` is unknown.
    ShapeError
        If ``floor_nodes`` is empty.

    Examples
    --------
    >>> import openseespy.opensees as ops
    >>> ops.wipe(); ops.model("basic", "-ndm", 1, "-ndf", 1)
    >>> for i in range(3):
    ...     ops.node(i, 0.0)
    >>> ops.fix(0, 1); ops.mass(1, 1e3); ops.mass(2, 1e3)
    >>> ops.uniaxialMaterial("Elastic", 1, 1e6)
    >>> ops.element("zeroLength", 1, 0, 1, "-mat", 1, "-dir", 1)
    >>> ops.element("zeroLength", 2, 1, 2, "-mat", 1, "-dir", 1)
    >>> s = from_opensees([1, 2], dampers=[(0, 1)], damping=None)
    >>> s.K, s.dampers
    (array([[ 2000000., -1000000.],
           [-1000000.,  1000000.]]), ((0, 1),))
    >>> ops.wipe()
    """
    ops = _ops()
    if isinstance(dof, bool) or not isinstance(dof, numbers.Integral) or dof < 1:
        raise ParameterError(f"from_opensees: argument `dof` = {dof!r} must be an integer >= 1",
                             argument="dof")
    nodes = list(floor_nodes)
    if not nodes:
        raise ShapeError("from_opensees: argument `floor_nodes` is empty",
                         argument="floor_nodes")
    if isinstance(damping, str) and damping != "opensees":
        raise ParameterError(f"from_opensees: argument `damping` = {damping!r}: use "
                             "'opensees', Rayleigh, ModalDamping, StoryDampers or None",
                             argument="damping")
    M, C, K, equations = _extract(ops)
    eqs = [_equation(equations, node, dof, "floor_nodes") for node in nodes]
    for node, e in zip(nodes, eqs):
        if e < 0:
            raise ParameterError(f"from_opensees: floor node {node} is fixed in DOF {dof}",
                                 argument="floor_nodes")
    if len(set(eqs)) != len(eqs):
        raise ParameterError("from_opensees: two floor nodes share one DOF (tied by equalDOF); "
                             "give one node per floor", argument="floor_nodes")
    pairs = []
    for j, pair in enumerate(dampers):
        try:
            a, b = pair
        except (TypeError, ValueError):
            raise ParameterError(f"from_opensees: damper {j} = {pair!r} is not a node pair",
                                 argument="dampers") from None
        floors = []
        for node in (a, b):
            e = _equation(equations, node, dof, "dampers")
            if e < 0:
                floors.append(0)
            elif e in eqs:
                floors.append(eqs.index(e) + 1)
            else:
                raise ParameterError(
                    f"from_opensees: damper {j} node {node} is neither a floor (of "
                    f"floor_nodes) nor a support in DOF {dof}", argument="dampers")
        pairs.append((floors[0], floors[1]))
    n_sys = M.shape[0]
    f = np.array(eqs)
    o = np.setdiff1d(np.arange(n_sys), f)
    heavy = o[np.any(M[o] != 0.0, axis=1) | np.any(M[:, o] != 0.0, axis=0)]
    if heavy.size:
        where: dict[int, tuple[int, int]] = {}
        for tag, dofs in equations.items():
            for d, e in enumerate(dofs):
                where.setdefault(e, (tag, d + 1))
        named = ", ".join(f"node {where[int(e)][0]} DOF {where[int(e)][1]}"
                          for e in heavy[:5] if int(e) in where)
        raise ParameterError(
            f"from_opensees: {heavy.size} DOF(s) outside the floors carry mass ({named}); a "
            "static condensation needs them massless (assign mass in DOF "
            f"{dof} of the floor nodes only)", argument="floor_nodes")
    if o.size:
        try:
            X = -np.linalg.solve(K[np.ix_(o, o)], K[np.ix_(o, f)])
        except np.linalg.LinAlgError:
            raise ParameterError("from_opensees: the condensed DOFs form a mechanism (their "
                                 "stiffness is singular)", argument="model") from None
        Psi = np.zeros((n_sys, f.size))
        Psi[f, np.arange(f.size)] = 1.0
        Psi[o] = X
    else:
        Psi = np.eye(n_sys)[:, f]
    Mc, Kc, Cc = (Psi.T @ A @ Psi for A in (M, K, C))
    Mc, Kc, Cc = (0.5 * (A + A.T) for A in (Mc, Kc, Cc))
    if damping is None:
        Cc = np.zeros_like(Kc)
    elif not isinstance(damping, str):
        if not isinstance(damping, (Rayleigh, ModalDamping, StoryDampers)):
            raise ParameterError(f"from_opensees: argument `damping` = {damping!r}: use "
                                 "'opensees', Rayleigh, ModalDamping, StoryDampers or None",
                                 argument="damping")
        Cc = damping.matrix(Mc, Kc)
    names = floor_names if floor_names is not None else [f"node {n}" for n in nodes]
    return Structure(M=Mc, C=Cc, K=Kc, dampers=pairs, floor_names=names, name=name)
