"""Internal-model tracking control of the valve actuator, thesis chapter 4, eqs. (4.1)-(4.33).

Submodules (imported explicitly; this package imports nothing, so that the stdlib-only
:mod:`camless.control.checks` stays cheap at Snakefile parse time):

- :mod:`camless.control.exosystem` -- references (4.28) and their exosystems (4.5)-(4.10)
- :mod:`camless.control.internal_model` -- internal models (4.26)/(4.33) as 2x2 rotation blocks
  with an exact zero-order hold per block
- :mod:`camless.control.design_model` -- the linear design model (analytic or identified)
- :mod:`camless.control.design` -- observer-based stabilizer by pole placement, the controller
  artifact, closed-loop eigenvalues, margins, peak |F1| (4.21)
- :mod:`camless.control.lmi` -- gain scheduling by LMIs (cvxpy + Clarabel), decay-bound check
- :mod:`camless.control.repetitive` -- robust repetitive control (4.27) with ZPETC M, low-pass Q
- :mod:`camless.control.closed_loop` -- compiled sampled-data closed loop on the nonlinear plant
- :mod:`camless.control.error_gfrf` -- tracking-error GFRFs F1..F3 (4.20)-(4.24), spectrum (4.16)
- :mod:`camless.control.claims` -- the thesis's claims of secs. 4.3.3 and 4.4.2 from arrays
- :mod:`camless.control.checks` -- cross-field config checks (standard library only)
"""
