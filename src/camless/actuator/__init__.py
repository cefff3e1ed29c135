"""Electrohydraulic camless valve actuator, thesis chapter 3, eqs. (3.23)-(3.36), Table 3.1.

Submodules (imported explicitly, so that the light ones stay cheap at Snakefile parse time):

- :mod:`camless.actuator.params` -- Table 3.1 and the inner-loop operating point
- :mod:`camless.actuator.equilibrium` -- equilibrium pressure and orifice pressure drops
- :mod:`camless.actuator.linear` -- linearization (A_1, B_0, C_1) and H_1
- :mod:`camless.actuator.checks` -- cross-field configuration checks
- :mod:`camless.actuator.claims` -- thesis claims computed from artifacts
"""
