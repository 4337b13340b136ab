"""The encodings are found both in the source tree and in an installed wheel."""

from __future__ import annotations

import subprocess
import sys
import zipfile
from pathlib import Path

from vbp_asp.asp.encodings import encoding_files, encodings_dir

ROOT = Path(__file__).resolve().parents[1]


def test_every_mode_finds_its_encodings() -> None:
    for mode in ("S", "O"):
        for strips in (True, False):  # the STRIPS and the ADL lists
            assert all(path.is_file() and path.parent == encodings_dir()
                       for path in encoding_files(mode, strips))


def test_a_built_wheel_ships_and_finds_the_encodings(tmp_path: Path) -> None:
    subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps",
                    "-q", "-w", str(tmp_path), str(ROOT)], check=True, timeout=300,
                   capture_output=True)
    (wheel,) = tmp_path.glob("*.whl")
    site = tmp_path / "site"
    with zipfile.ZipFile(wheel) as archive:
        archive.extractall(site)
    shipped = {p.name for p in (site / "vbp_asp" / "encodings_data").glob("*.lp")}
    assert shipped == {p.name for p in (ROOT / "encodings").glob("*.lp")}
    probe = ("import vbp_asp.asp.encodings as r; "
             "print(r.encodings_dir()); assert all(p.is_file() for p in r.encoding_files('O'))")
    run = subprocess.run([sys.executable, "-c", probe], cwd=tmp_path, capture_output=True,
                         text=True, timeout=60, env={"PYTHONPATH": str(site), "PATH": ""})
    assert run.returncode == 0, run.stderr
    assert Path(run.stdout.strip()) == site / "vbp_asp" / "encodings_data"
