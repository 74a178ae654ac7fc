"""The command line's JSON and table output (``python -m wingstore``).

Independent reason for the numbers: the CLI and the Python API
(wingstore.modes / static_response / divergence) are the same analysis
through two interfaces, and ``json.dumps`` writes floats with ``repr``
(round trip exact), so the JSON must equal the API results to round-off;
1e-12 relative is asked.  The key names are those of ``wingstore.cli``
(and README.md).
"""

from __future__ import annotations

import itertools
import json
import subprocess
import sys
from importlib.metadata import version
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml

import wingstore
from tests.conftest import goland_dict

ROOT = Path(__file__).resolve().parents[1]
GOLAND_YAML = ROOT / "examples" / "goland.yaml"
STORES_YAML = ROOT / "examples" / "goland_stores.yaml"
RTOL = 1e-12


def _run(*args: str | Path) -> str:
    """stdout of a successful ``python -m wingstore ...`` (exit 0, nothing on stderr)."""
    proc = subprocess.run([sys.executable, "-m", "wingstore", *map(str, args)],
                          capture_output=True, text=True, timeout=120, check=False, cwd=ROOT)
    assert proc.returncode == 0, proc.stderr
    assert proc.stderr == ""
    return proc.stdout


def _json(*args: str | Path) -> dict[str, Any]:
    return json.loads(_run(*args, "--json"))


@pytest.fixture
def swept_back_45(tmp_path: Path) -> Path:
    """Goland wing swept back 45 deg: it does not diverge (the API result of
    tests/test_goland.py::test_strongly_swept_back_wing_does_not_diverge)."""
    path = tmp_path / "swept45.yaml"
    path.write_text(yaml.safe_dump(goland_dict(wing={"sweep": 45.0})), encoding="utf-8")
    return path


# ------------------------------------------------------------------ modes
@pytest.mark.parametrize("path", [GOLAND_YAML, STORES_YAML], ids=["goland", "goland_stores"])
def test_modes_json_matches_api(path: Path):
    """frequencies_hz ascending and positive, one string label per mode, equal to the API."""
    data = _json("modes", path)
    assert {"frequencies_hz", "mode_labels"} <= data.keys()
    freqs, labels = data["frequencies_hz"], data["mode_labels"]
    assert isinstance(freqs, list) and isinstance(labels, list)
    assert len(freqs) == len(labels) == 6  # --count default 6 (cli.py)
    assert all(isinstance(s, str) for s in labels)
    assert all(f > 0 for f in freqs)
    assert all(a < b for a, b in itertools.pairwise(freqs))
    api = wingstore.modes(wingstore.load_case(path), count=6)
    np.testing.assert_allclose(freqs, api.frequencies_hz, rtol=RTOL, atol=0)
    assert tuple(labels) == api.labels


def test_modes_json_count():
    """--count N gives the N lowest modes of the default listing."""
    three = _json("modes", GOLAND_YAML, "--count", "3")
    six = _json("modes", GOLAND_YAML)
    assert len(three["frequencies_hz"]) == len(three["mode_labels"]) == 3
    np.testing.assert_allclose(three["frequencies_hz"], six["frequencies_hz"][:3], rtol=RTOL)
    assert three["mode_labels"] == six["mode_labels"][:3]


def test_modes_table_mentions_first_frequency():
    """The human-readable table prints each frequency with 4 decimals (cli._modes)."""
    out = _run("modes", GOLAND_YAML, "--count", "3")
    first = wingstore.modes(wingstore.load_case(GOLAND_YAML), count=1).frequencies_hz[0]
    lines = out.splitlines()
    assert len(lines) == 4 and "frequency (Hz)" in lines[0]
    assert f"{first:.4f}" in lines[1] and "1st bending" in lines[1]


# ----------------------------------------------------------------- static
@pytest.mark.parametrize("path", [GOLAND_YAML, STORES_YAML], ids=["goland", "goland_stores"])
def test_static_json_matches_api(path: Path):
    """eta runs from 0 to 1; theta_eff_ratio has one value per station; both equal the API."""
    data = _json("static", path, "--pressure-ratio", "0.7")
    assert {"eta", "theta_eff_ratio"} <= data.keys()
    eta, ratio = data["eta"], data["theta_eff_ratio"]
    assert len(eta) == len(ratio) > 2
    assert eta[0] == 0.0 and eta[-1] == 1.0
    assert all(a < b for a, b in itertools.pairwise(eta))
    api = wingstore.static_response(wingstore.load_case(path), pressure_ratio=0.7)
    np.testing.assert_allclose(eta, api.eta, rtol=RTOL, atol=0)
    np.testing.assert_allclose(ratio, api.theta_eff_ratio, rtol=RTOL, atol=0)
    assert data["pressure_pa"] == pytest.approx(api.pressure_pa, rel=RTOL)


def test_static_json_at_given_pressure():
    """--pressure q_n (Pa) is used as given (cli._static -> static_response(pressure=...))."""
    data = _json("static", STORES_YAML, "--pressure", "20000")
    api = wingstore.static_response(wingstore.load_case(STORES_YAML), pressure=20000.0)
    assert data["pressure_pa"] == 20000.0
    np.testing.assert_allclose(data["theta_eff_ratio"], api.theta_eff_ratio, rtol=RTOL, atol=0)


def test_static_table_mentions_pressure():
    """The table's first line gives q_n with 6 significant digits (cli._static)."""
    out = _run("static", GOLAND_YAML, "--pressure-ratio", "0.7")
    api = wingstore.static_response(wingstore.load_case(GOLAND_YAML), pressure_ratio=0.7)
    assert out.splitlines()[0] == f"q_n = {api.pressure_pa:.6g} Pa"


# ------------------------------------------------------------- divergence
@pytest.mark.parametrize("path", [GOLAND_YAML, STORES_YAML], ids=["goland", "goland_stores"])
def test_divergence_json_matches_api(path: Path):
    data = _json("divergence", path)
    assert {"divergence_pressure_pa", "divergence_speed_m_s"} <= data.keys()
    api = wingstore.divergence(wingstore.load_case(path))
    assert api.pressure_pa is not None
    assert data["divergence_pressure_pa"] == pytest.approx(api.pressure_pa, rel=RTOL)
    assert data["divergence_speed_m_s"] == pytest.approx(api.speed_m_s, rel=RTOL)


def test_divergence_json_null_when_swept_back(swept_back_45: Path):
    """No divergence: both values are JSON null, as the API's None."""
    data = _json("divergence", swept_back_45)
    assert data["divergence_pressure_pa"] is None
    assert data["divergence_speed_m_s"] is None
    api = wingstore.divergence(wingstore.load_case(swept_back_45))
    assert api.pressure_pa is None and api.speed_m_s is None


def test_divergence_table():
    """README.md's worked example prints q_n and V with 6 significant digits."""
    out = _run("divergence", GOLAND_YAML)
    api = wingstore.divergence(wingstore.load_case(GOLAND_YAML))
    assert f"q_n = {api.pressure_pa:.6g} Pa" in out
    assert f"V   = {api.speed_m_s:.6g} m/s" in out


def test_divergence_table_when_swept_back(swept_back_45: Path):
    assert "no divergence" in _run("divergence", swept_back_45)


# ---------------------------------------------------------------- version
def test_version():
    """--version prints the installed distribution's version (argparse "version" action)."""
    out = _run("--version")
    assert out == f"wingstore {wingstore.__version__}\n"
    assert wingstore.__version__ == version("wingstore")


def test_a_missing_compiled_solver_is_one_line_and_only_for_p_k(tmp_path):
    """Without the compiled part (not built, or older than _pk.c), flutter and vg end in
    one line naming it and what to do, exit status 1; divergence does not need it."""
    script = (
        "import sys; sys.modules['wingstore._pk'] = None\n"
        "from wingstore.cli import main\n"
        "sys.exit(main(sys.argv[1:]))\n")
    for args, status in ((["flutter"], 1), (["vg", "--speeds", "50:100:3"], 1),
                         (["divergence"], 0)):
        done = subprocess.run([sys.executable, "-c", script, *args, str(GOLAND_YAML)],
                              capture_output=True, text=True, cwd=ROOT)
        assert done.returncode == status, done.stderr
        if status:
            assert done.stderr.count("\n") == 1, done.stderr
            assert done.stderr.startswith("wingstore: error: the compiled part of the "
                                          "flutter solver is not built"), done.stderr
            assert "make .venv/.installed-stamp" in done.stderr
            assert not done.stdout
