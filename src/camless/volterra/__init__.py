"""Analytic nonlinear frequency-domain model: Volterra series of the actuator, thesis 3.2-3.3.

Submodules (imported explicitly; this package imports nothing, so that the stdlib-only
:mod:`camless.volterra.checks` stays cheap at Snakefile parse time):

- :mod:`camless.volterra.taylor` -- exact Taylor coefficients A_k in Kronecker form (3.37)
- :mod:`camless.volterra.carleman` -- Carleman bilinearization (3.39)-(3.43)
- :mod:`camless.volterra.gfrf` -- GFRFs: literal (3.44)-(3.47) and recursive harmonic probing
- :mod:`camless.volterra.spectra` -- harmonic output spectra of single tones (3.10)-(3.11)
- :mod:`camless.volterra.compare` -- model-versus-simulation errors per harmonic and order
- :mod:`camless.volterra.claims` -- the thesis's claims of sec. 3.3.2 computed from arrays
- :mod:`camless.volterra.checks` -- cross-field config checks (standard library only)
"""
