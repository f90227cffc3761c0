# conda-forge environment for Windows users and for Binder / JupyterHub.
# The same dependencies as pyproject.toml (tests/test_packaging.py keeps the two in step).
#   conda env create -f environment.yml
#   conda activate coursekit
#   pip install --no-deps -e .
#   jupyter lab notebooks
# On Binder, postBuild runs the pip line and apt.txt brings the EGL libraries for off-screen rendering.
name: coursekit
channels:
  - conda-forge
dependencies:
  - python>=3.10
  - pip
  # the math and the notebooks
  - numpy>=1.24
  - matplotlib-base>=3.7
  - ipywidgets>=8.1
  - ipyevents>=2.0
  - pyvista>=0.44
  - pillow>=9
  - trame
  - trame-vtk
  - trame-vuetify
  - jupyter-server-proxy
  - jupyterlab>=4.0
  # tests (make test, or pytest)
  - pytest>=8
  - pytest-xdist>=3.5
  - nbval>=0.11
  - hypothesis>=6.100
  - scipy>=1.14
  - playwright>=1.45
  - tomli>=2
