# conda / Binder environment. Kept in sync with pyproject.toml by tests/test_project.py:
# the runtime and test dependencies, with the same lower bounds. otter-grader (pinned in
# pyproject.toml) comes with the `pip: -e .` step below.
name: quatlib
channels:
  - conda-forge
dependencies:
  - python>=3.11
  - pip
  - numpy>=1.24
  - matplotlib>=3.7
  - pyvista>=0.44
  - ipywidgets>=8.0
  - jupyterlab>=4.0
  - ipykernel>=6.20
  - nbclient>=0.7
  - imageio>=2.31
  - imageio-ffmpeg>=0.4.9
  - pytest>=7.4
  - nbval>=0.11
  - hypothesis>=6.80
  - scipy>=1.14
  - pyyaml>=6.0
  - pytransform3d>=3.0
  - rowan>=1.3
  - pip:
      - -e .
