"""The identified-model artifact ``identified.h5``: the contract the control strand reads.

Layout (every dataset with a ``units`` attribute; see docs/artifacts.md)::

    /<structure>/numerator    (m+1,)  B(s) coefficients, descending powers of s, [0] = 1 (monic)
    /<structure>/denominator  (n+1,)  A(s) coefficients, descending powers of s, [0] = 1
    /<structure>/poles        (n,)    complex, rad/s, Re < 0
    /<structure>/zeros        (m,)    complex, rad/s, Re < 0
    /<structure>/c            (4,)    static coefficients c_1..c_4 of f(x) = sum c_k x^k (3.49)
    /<structure>/order        (2,)    [n, m]
    /validation/...           the order-selection curve (degree, n, m, train_rms,
                              validation_rms, iterations, status)
    /sk/...                   the SK fit (d, omega_scale, iterations, converged, cost)
    /held_out_f               frequencies held out of every fit [Hz]

``<structure>`` is ``wiener`` and ``hammerstein``; both hold the same linear block (shared, as
in the thesis).  Normalization: ``G(s) = B(s) / A(s)`` with ``s`` in rad/s and both polynomials
monic (the thesis's ``b_m = 1``, (3.48)); ``u`` and ``y`` in m; the Wiener model is
``y = f(G u)``, the Hammerstein model ``y = G f(u)``; their GFRFs (3.50)/(3.51) are in
``m^(1-n)``.  The internal signal ``G u`` has no physical unit of its own: its scale is fixed by
the monic numerator and compensated by ``c`` (any ``(alpha G, f(./alpha))`` is the same system).
"""

from __future__ import annotations

import os

import numpy as np

from camless.identification.block_models import STRUCTURES, BlockModel
from camless.identification.linear_block import LinearBlock

__all__ = ["NORMALIZATION", "identified_data", "read_identified"]

NORMALIZATION = ("G(s) = B(s)/A(s), s in rad/s, A and B monic (b_m = 1); u, y in m; "
                 "Wiener y = f(G u), Hammerstein y = G f(u), f(x) = c1 x + c2 x^2 + c3 x^3 + "
                 "c4 x^4; H_n in m^(1-n)")


def identified_data(res, hs) -> dict:
    """``attrs`` and ``data`` of ``identified.h5`` for camless.artifacts.write_artifact."""
    from camless.artifacts import Data

    data = {}
    for s, model in res.models.items():
        b = model.block
        data[f"{s}/numerator"] = Data(b.numerator, "(rad/s)^k", "B(s), descending powers, "
                                      "monic")
        data[f"{s}/denominator"] = Data(b.denominator, "(rad/s)^k", "A(s), descending powers, "
                                        "monic")
        data[f"{s}/poles"] = Data(b.poles, "rad/s", "poles of G (stable)")
        data[f"{s}/zeros"] = Data(b.zeros, "rad/s", "zeros of G (minimum phase)")
        data[f"{s}/c"] = Data(model.c, "m^(1-k) x scale of G u", "c_1..c_4 of (3.49)")
        data[f"{s}/order"] = Data(np.array([b.n, b.m]), "1", "[n, m]")
    sel = res.selection
    data.update({
        "validation/degree": Data(sel.degree, "1", "n + m tried"),
        "validation/n": Data(sel.n, "1", "poles found (-1: rejected)"),
        "validation/m": Data(sel.m, "1", "zeros found (-1: rejected)"),
        "validation/train_rms": Data(sel.train_rms, "rad", "RMS phase error, fitting tones"),
        "validation/validation_rms": Data(sel.validation_rms, "rad",
                                          "RMS phase error, held-out tones"),
        "validation/iterations": Data(sel.iterations, "1", "SK iterations"),
        "validation/status": Data(list(sel.status), "", "ok or why rejected"),
        "validation/chosen": Data(sel.chosen, "1", "index of the chosen degree"),
        "sk/d": Data(res.sk.d, "1", "D(s/omega_scale) coefficients, ascending"),
        "sk/omega_scale": Data(res.sk.omega_scale, "rad/s", "frequency scale of the SK fit"),
        "sk/iterations": Data(res.sk.iterations, "1", "SK iterations"),
        "sk/converged": Data(res.sk.converged, "", "stopping rule met"),
        "sk/cost": Data(res.sk.cost, "1", "sum |T_hat - T|^2 (3.75), fitting tones"),
        "held_out_f": Data(np.unique(hs.f_hz[res.held_out]), "Hz", "frequencies held out"),
    })
    attrs = {"structures": list(res.models), "normalization": NORMALIZATION,
             "n": res.block.n, "m": res.block.m}
    return {"attrs": attrs, "data": data}


def read_identified(path: str | os.PathLike) -> dict:
    """``{structure: BlockModel}`` from ``identified.h5``.

    Raises
    ------
    camless.artifacts.ArtifactError
        If the file is missing, of another stage, or lacks a dataset of the layout.
    """
    from camless.artifacts import read_artifact

    need = [f"{s}/{k}" for s in STRUCTURES for k in ("poles", "zeros", "c")]
    art = read_artifact(path, stage="identification_fit", require=need)
    return {s: BlockModel(s, LinearBlock(np.atleast_1d(art[f"{s}/poles"]).astype(complex),
                                         np.atleast_1d(art[f"{s}/zeros"]).astype(complex)),
                          np.asarray(art[f"{s}/c"], dtype=float))
            for s in STRUCTURES}
