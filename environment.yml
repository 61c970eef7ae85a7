# conda-forge equivalent of pyproject.toml (tests/test_environment.py keeps the two in step)
name: switchsurf
channels:
  - conda-forge
dependencies:
  - python>=3.10
  - pip
  # core
  - numpy>=1.24
  - scipy>=1.11
  - matplotlib>=3.7
  # notebooks
  - ipywidgets>=8
  - jupyterlab>=4
  - ipykernel>=6
  # test
  - pytest>=7
  - nbval>=0.10
  - hypothesis>=6
  - voila>=0.5
  - playwright>=1.40
  - pytest-playwright>=0.4
  # cluster (optional, pip extra switchsurf[cluster]): contact_geometry(executor=Client(...).get_executor());
  # conda-forge's dask brings dask.distributed
  - dask>=2023.1
  # docs
  - sphinx>=7.3
  - pydata-sphinx-theme>=0.15
  - myst-nb>=1.1
  - numpydoc>=1.7
  - pip:
      - -e .
