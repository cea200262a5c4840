# For `snakemake --sdm conda`: the same pins as requirements.txt (a test checks they agree),
# and the package itself from this checkout (pip resolves the path from this file's folder).
channels:
  - conda-forge
dependencies:
  - python=3.11
  - numpy=2.4.6
  - numba=0.68.1
  - scipy=1.17.1
  - pandas=3.1.2
  - pyarrow=26.0.1
  - matplotlib=3.11.2
  - pyfftw=0.15.1
  - pyyaml=6.0.4
  - jsonschema=4.26.0
  - pip
  - pip:
      - --no-deps
      - --editable=../..
