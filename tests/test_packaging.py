"""The install routes stay in step, and importing the math stays light."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import pytest

try:
    import tomllib
except ModuleNotFoundError:  # Python 3.10
    import tomli as tomllib

ROOT = Path(__file__).resolve().parents[1]

# pip names whose conda-forge package is called differently: the first name carries the version bound;
# an extra expands to the packages it brings (they must be present, unpinned).
CONDA_NAMES = {
    "matplotlib": ["matplotlib-base"],
    "pyvista[jupyter]": ["pyvista", "trame", "trame-vtk", "trame-vuetify", "jupyter-server-proxy"],
}
CONDA_ONLY = {"python", "pip"}  # what conda needs beside the project's own dependencies

MATH_MODULES = [
    "rotations", "quaternions", "arcball", "matrix_stack", "skeleton", "splines", "ik", "morph", "skinning",
    "timing", "procedural", "physics", "mocap",
]


def _split(req: str) -> tuple[str, str]:
    """'pyvista[jupyter]>=0.44; marker' -> ('pyvista[jupyter]', '>=0.44')."""
    req = req.split(";")[0].strip()
    m = re.match(r"^([A-Za-z0-9_.\-]+(?:\[[^\]]+\])?)\s*(.*)$", req)
    assert m, f"cannot parse requirement {req!r}"
    return m.group(1).lower().replace("_", "-"), m.group(2).replace(" ", "")


def _pyproject() -> dict[str, str]:
    meta = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    reqs = list(meta["dependencies"]) + list(meta["optional-dependencies"]["test"])
    return dict(_split(r) for r in reqs)


def _environment_yml() -> dict[str, str]:
    deps: dict[str, str] = {}
    in_deps = False
    for line in (ROOT / "environment.yml").read_text().splitlines():
        if re.match(r"^dependencies:\s*$", line):
            in_deps = True
            continue
        if in_deps and re.match(r"^\S", line):
            in_deps = False
        m = re.match(r"^\s+-\s+([A-Za-z0-9_.\-]+)\s*(.*?)\s*(#.*)?$", line)
        if in_deps and m:
            deps[m.group(1).lower()] = m.group(2).replace(" ", "")
    return deps


def _conda_names(pip_name: str) -> list[str]:
    return CONDA_NAMES.get(pip_name, [pip_name.split("[")[0]])


def test_environment_yml_has_every_pyproject_dependency_with_the_same_lower_bound():
    pip, conda = _pyproject(), _environment_yml()
    missing, drifted = [], []
    for name, spec in pip.items():
        primary, *brought = _conda_names(name)
        missing += [f"{c} (for {name})" for c in [primary, *brought] if c not in conda]
        if primary in conda and conda[primary] != spec:
            drifted.append(f"{primary}: environment.yml {conda[primary]!r}, pyproject.toml {spec!r}")
    assert not missing, f"environment.yml lacks: {', '.join(missing)}"
    assert not drifted, "version bounds drifted: " + "; ".join(drifted)


def test_environment_yml_has_nothing_that_pyproject_lacks():
    pip, conda = _pyproject(), _environment_yml()
    known = set(CONDA_ONLY).union(*(_conda_names(name) for name in pip))
    extra = sorted(set(conda) - known)
    assert not extra, f"environment.yml has dependencies pyproject.toml does not: {extra}"


def test_importing_the_math_loads_no_view_or_widget_library():
    code = (
        "import sys, coursekit\n"
        + "".join(f"import coursekit.{m}\n" for m in MATH_MODULES)
        + "heavy = [m for m in ('pyvista', 'vtk', 'vtkmodules', 'ipywidgets', 'matplotlib', 'scipy', 'IPython')"
        " if m in sys.modules]\n"
        "print(','.join(heavy))\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "", f"importing coursekit's math pulled in: {out.stdout.strip()}"


@pytest.mark.parametrize("module", MATH_MODULES)
def test_math_module_sources_do_not_import_the_view_layer(module):
    src = (ROOT / "coursekit" / f"{module}.py").read_text()
    top_level = [ln for ln in src.splitlines() if re.match(r"^(import|from)\s", ln)]
    offenders = [ln for ln in top_level if re.search(r"\b(pyvista|vtk|ipywidgets|ipyevents|matplotlib)\b", ln)]
    assert not offenders, f"coursekit/{module}.py imports at top level: {offenders}"


def test_start_here_links_every_lecture_notebook_and_nothing_missing():
    import json

    cells = json.loads((ROOT / "notebooks" / "00_start_here.ipynb").read_text())["cells"]
    text = "".join("".join(c["source"]) for c in cells if c["cell_type"] == "markdown")
    linked = set(re.findall(r"\]\(([0-9]{2}_[a-z0-9_]+\.ipynb)\)", text))
    present = {p.name for p in (ROOT / "notebooks").glob("[0-9][0-9]_*.ipynb")} - {"00_start_here.ipynb"}
    assert present, "no lecture notebooks found"
    assert not present - linked, f"notebooks not linked from 00_start_here: {sorted(present - linked)}"
    assert not linked - present, f"00_start_here links notebooks that do not exist: {sorted(linked - present)}"
