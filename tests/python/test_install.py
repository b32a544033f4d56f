"""`cmake --install` lays the package out where Debian's Python imports it from."""

import os
import subprocess
import sys

import pytest


@pytest.mark.skipif("RELIEFSEG_BUILD_DIR" not in os.environ, reason="needs the build tree")
def test_the_installed_package_imports(tmp_path):
    subprocess.run(["cmake", "--install", os.environ["RELIEFSEG_BUILD_DIR"], "--prefix", tmp_path,
                    "--component", "Unspecified"], check=True, capture_output=True)
    version = f"python{sys.version_info.major}.{sys.version_info.minor}"
    site = tmp_path / "lib" / version / "dist-packages"
    code = ("import reliefseg, numpy as np; "
            "m = reliefseg.Mesh.from_arrays(np.eye(3), [[0, 1, 2]]); "
            "print(reliefseg.__file__, m.n_faces)")
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         env={**os.environ, "PYTHONPATH": str(site)}, cwd=tmp_path, check=True)
    assert run.stdout.startswith(str(site)) and run.stdout.split()[1] == "1"
    assert (site / "reliefseg" / "__init__.pyi").exists()
