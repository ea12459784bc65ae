"""The package installs cleanly: `pip install -e .` in a fresh venv prints no warning.

setuptools' default editable mode for this flat layout (a meta-path finder) warns about
folders named like the packages; `package-dir = {"" = "."}` in pyproject.toml makes the
editable install a plain .pth of the repository root, which warns about nothing.
"""

from __future__ import annotations

import subprocess
import venv
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def test_an_editable_install_in_a_fresh_venv_prints_no_warning(tmp_path: Path) -> None:
    env_dir = tmp_path / "venv"
    venv.EnvBuilder(with_pip=True).create(env_dir)
    pip = env_dir / "bin" / "pip"
    # --no-deps: the dependencies are the constraints' wheels, not what is checked here
    res = subprocess.run([str(pip), "install", "--no-deps", "--no-cache-dir", "-e", str(ROOT)],
                         capture_output=True, text=True, timeout=300)
    assert res.returncode == 0, res.stdout[-3000:] + res.stderr[-3000:]
    text = res.stdout + res.stderr
    noise = [ln for ln in text.splitlines()
             if ("warn" in ln.lower() or "!!" in ln or "deprecat" in ln.lower())
             # pip's own advice about itself is not the package's
             and "new release of pip" not in ln and "pip install --upgrade pip" not in ln]
    assert not noise, "\n".join(noise)
    out = subprocess.run([str(env_dir / "bin" / "python"), "-c",
                          "import hil, plant_server, rac, ase_wire; print(hil.__file__)"],
                         capture_output=True, text=True, timeout=60, cwd=tmp_path)
    assert out.returncode == 0 and Path(out.stdout.strip()).parent == ROOT / "hil", out
