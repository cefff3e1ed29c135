"""Chapter 2 engine models, thesis sections 2.2-2.4, eqs. (2.1)-(2.28), Table 2.1.

Submodules (imported explicitly, so that the light ones stay cheap at Snakefile parse time):

- :mod:`camless.engine.table` -- Table 2.1 (stdlib only)
- :mod:`camless.engine.checks` -- cross-field configuration checks (stdlib only)
- :mod:`camless.engine.gas` -- ideal-gas properties
- :mod:`camless.engine.geometry` -- slider-crank kinematics and volume (2.1)-(2.4)
- :mod:`camless.engine.valves` -- C^1 lift profiles and orifice flow (2.10)-(2.12)
- :mod:`camless.engine.heat_transfer` -- Woschni heat transfer (2.8)-(2.9)
- :mod:`camless.engine.params` -- :class:`EngineModel` and its construction from config
- :mod:`camless.engine.single_zone` -- cylinder volume system (2.5)-(2.7)
- :mod:`camless.engine.twozone` -- two-zone charge mixing model (2.13)-(2.28)
- :mod:`camless.engine.solver` -- compiled Dormand-Prince integration and failure reporting
- :mod:`camless.engine.cantera_reference` -- independent Cantera reference engine
- :mod:`camless.engine.calibration` -- least-squares fit of C_d and alpha (Fig. 2.5)
- :mod:`camless.engine.studies` -- eta sweep (Fig. 2.6), valve-timing studies (Figs. 2.12-2.14),
  lift-profile sensitivity
- :mod:`camless.engine.claims` -- thesis claims computed from the study arrays
"""
