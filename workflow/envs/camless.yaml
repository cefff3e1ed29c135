# Conda environment for users of `snakemake --software-deployment-method conda`.
# The pinned dependency bounds live in pyproject.toml; this installs the project into the env.
channels:
  - conda-forge
  - nodefaults
dependencies:
  - python =3.11
  - pip
  - pip:
      - -e ../..
