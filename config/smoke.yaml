# Smoke workflow (CI and `make test`): the same science as config.yaml, smaller sizes only.
actuator:
  h1:
    n_frequencies: 199
