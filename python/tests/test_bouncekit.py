"""The Python module against the CLI (ctest python.module).

Every record is compared with the CLI's --json output (json.loads) or CSV
(float() of the shortest round-trip text) with ==: to the last bit, no
tolerance, since both run the same C++ code on the same inputs. Bad arguments
must raise ValueError with the message the CLI prints before exiting 2.
"""

import json
import os
import subprocess
import tempfile
import threading
import time

import numpy as np
import pytest

import bouncekit as bk

EXE = os.environ.get("BOUNCEKIT_EXE", "build/bouncekit")
SRC = os.environ.get("BOUNCEKIT_SOURCE_DIR", ".")
NEVER_WRITTEN = os.path.join(tempfile.mkdtemp(prefix="bouncekit-pytest-"), "x.csv")  # bad input stops before it


def cli(*args, status=0):
    r = subprocess.run([EXE, *map(str, args)], capture_output=True, text=True, check=False)
    assert r.returncode == status, r.stderr
    return r


def cli_json(*args):
    return json.loads(cli(*args, "--json").stdout)


def cli_error(*args):
    """The message of the CLI's exit-2 error."""
    err = cli(*args, status=2).stderr
    prefix = "bouncekit: error: "
    assert err.startswith(prefix), err
    return err[len(prefix):].strip()


def read_csv(path):
    lines = [l for l in open(path, encoding="utf-8") if not l.startswith("#")]
    names = lines[0].strip().split(",")
    rows = [[float(x) for x in l.strip().split(",")] for l in lines[1:]]
    return {n: np.array([r[k] for r in rows]) for k, n in enumerate(names)}


@pytest.mark.parametrize("kw, flags", [
    (dict(St=58, rho_ratio=8.342, h_min=1e-3, e_dc=0.97), []),
    (dict(St=12, rho_ratio=2.5, h_min=1e-4, e_dc=0.9, added_mass="exact", bounces=3, h0=5), 
     ["--added-mass", "exact", "--bounces", 3, "--h0", 5]),
    (dict(St=300, rho_ratio=8.342, h_min=1e-5, e_dc=1.0, rtol=1e-8, added_mass_gradient=True),
     ["--rtol", 1e-8, "--added-mass-gradient"]),
    (dict(St=40, rho_ratio=8.342, h_min=1e-3, e_dc=0.97, history=True), ["--history"]),
])
def test_reduced_equals_the_cli(kw, flags):
    expected = cli_json("reduced", "--St", kw["St"], "--rho-ratio", kw["rho_ratio"], "--hmin", kw["h_min"],
                        "--edc", kw["e_dc"], *flags)
    assert bk.reduced(**kw) == expected


def test_reduced_case_file_equals_the_cli():
    case = os.path.join(SRC, "verify/cases/reduced-steel-oil.toml")
    assert bk.reduced(case=case) == cli_json("reduced", "--case", case)


def test_sweep_equals_the_cli_csv(tmp_path):
    spec = dict(St="10:1000:6log", h_min="1e-5:1e-2:4log")
    csv = tmp_path / "s.csv"
    cli("sweep", "--St", spec["St"], "--hmin", spec["h_min"], "--rho-ratio", 8.342, "--edc", 0.97, "--csv", csv,
        "--jobs", 2)
    expected = read_csv(csv)
    got = bk.sweep(**spec, rho_ratio=8.342, e_dc=0.97, jobs=2)
    assert list(got) == list(expected) == list(bk.sweep_columns)
    for name, column in expected.items():
        assert got[name].dtype == np.float64 and got[name].shape == (24,)
        assert np.array_equal(got[name], column, equal_nan=True), name
    # A shard equals the CLI's shard and its slice of the whole grid; the grid given as sequences of
    # the CLI's values (np.geomspace may differ from the CLI's exp(log) by an ulp).
    csv1 = tmp_path / "s1.csv"
    cli("sweep", "--St", spec["St"], "--hmin", spec["h_min"], "--rho-ratio", 8.342, "--edc", 0.97, "--csv", csv1,
        "--shard", "1/3")
    part = bk.sweep(St=np.unique(expected["St_t"]), h_min=list(np.unique(expected["h_min"])), rho_ratio=8.342,
                    e_dc=0.97, shard="1/3")
    for name, column in read_csv(csv1).items():
        assert np.array_equal(part[name], column, equal_nan=True), name
        assert np.array_equal(part[name], expected[name][8:16], equal_nan=True), name


def test_sweep_releases_the_gil():
    # While the sweep runs on its C++ thread, this Python thread must keep running:
    # with the GIL held it would not be scheduled before the sweep's end.
    done = []
    t = threading.Thread(target=lambda: done.append(bk.sweep(St="10:1000:40log", h_min="1e-5:1e-2:50log",
                                                             rho_ratio=8.342, e_dc=0.97, jobs=1)))
    t.start()
    ticks = 0
    while t.is_alive():
        ticks += 1
        time.sleep(0.001)
    t.join()
    assert len(done[0]["eps"]) == 2000
    assert ticks > 10


def test_brenner_is_vectorised_and_equals_the_cli():
    gaps = np.array([[1e-9, 1e-4, 0.01], [0.5, 3.0, 100.0]])
    lam = bk.brenner_lambda(gaps)
    assert lam.shape == gaps.shape
    for g, v in zip(gaps.ravel(), lam.ravel()):
        record = cli_json("brenner", "--gap", repr(float(g)))
        assert v == record["lambda"]
        assert bk.brenner(float(g)) == record
    assert bk.brenner_lambda(0.01) == bk.brenner(0.01)["lambda"]


def test_added_mass_forms():
    h = np.array([0.0, 0.1, 1.0, 10.0])
    # eq 5.4 as written; pow in C++ and ** in Python may differ by an ulp each: 1e-15 relative.
    np.testing.assert_allclose(bk.added_mass(h), 0.5 * (1 + 1.591 * (1.917 + h) ** -3.887), rtol=1e-15, atol=0)
    r = 1 / (1 + h)
    np.testing.assert_allclose(bk.added_mass(h, kind="milne-thomson"), 0.5 * (1 + 0.375 * r**3), rtol=1e-15, atol=0)
    assert np.all(bk.added_mass(h, kind="constant") == 0.5)
    exact = bk.added_mass(h, kind="exact")
    # The image series falls from its wall value to 1/2 + 3/16 (a/(a+h))^3 far away; the next
    # term of Milne-Thomson's expansion is O((a/(a+h))^6) = 6e-7 of 1/2 at h = 10 a: 1e-5 absolute.
    assert np.all(np.diff(exact) < 0)
    assert abs(exact[-1] - bk.added_mass(10.0, kind="milne-thomson")) < 1e-5


def test_ehd_equals_the_cli():
    got = bk.ehd(St=30, epsilon=1e-3, n=120)
    expected = cli_json("ehd", "--St", 30, "--epsilon", 1e-3, "--n", 120)
    got.pop("seconds"), expected.pop("seconds")  # wall time
    assert got == expected


def test_infer_roughness_equals_the_cli():
    assert bk.infer_roughness(0.8, St_impact=55) == cli_json("infer-roughness", "--eps", 0.8, "--St-impact", 55)
    assert (bk.infer_roughness(0.5, St=30, rho_ratio=3.0, e_dc=0.9, added_mass="constant") ==
            cli_json("infer-roughness", "--eps", 0.5, "--St", 30, "--rho-ratio", 3.0, "--edc", 0.9,
                     "--added-mass", "constant"))


def test_uncertainty_equals_the_cli():
    spec = "edc=0.97+-0.02,hmin=1e-4*[0.5,2]"
    expected = cli_json("reduced", "--St", 58, "--rho-ratio", 8.342, "--hmin", 1e-4, "--edc", 0.97,
                        "--uncertainty", spec, "--samples", 64, "--seed", 7, "--jobs", 2)["uncertainty"]
    got = bk.uncertainty(spec, St=58, rho_ratio=8.342, h_min=1e-4, e_dc=0.97, samples=64, seed=7, jobs=1)
    samples = got.pop("eps_samples")
    assert got == expected
    assert samples.shape == (64,) and samples.min() <= got["eps"]["median"] <= samples.max()


@pytest.mark.parametrize("call, flags", [
    (lambda: bk.reduced(St=58, rho_ratio=8.342, h_min=30, e_dc=0.97),
     ["reduced", "--St", 58, "--rho-ratio", 8.342, "--hmin", 30, "--edc", 0.97]),
    (lambda: bk.reduced(St=58, rho_ratio=0.5, h_min=1e-3, e_dc=0.97),
     ["reduced", "--St", 58, "--rho-ratio", 0.5, "--hmin", 1e-3, "--edc", 0.97]),
    (lambda: bk.reduced(St=58, rho_ratio=8.342),
     ["reduced", "--St", 58, "--rho-ratio", 8.342]),
    (lambda: bk.sweep(St="0:100:5log", rho_ratio=8.342, e_dc=0.97),
     ["sweep", "--St", "0:100:5log", "--rho-ratio", 8.342, "--edc", 0.97, "--csv", NEVER_WRITTEN]),
    (lambda: bk.sweep(rho_ratio=8.342, e_dc=1.5),
     ["sweep", "--rho-ratio", 8.342, "--edc", 1.5, "--csv", NEVER_WRITTEN]),
    (lambda: bk.sweep(rho_ratio=8.342, e_dc=0.97, shard="3/3"),
     ["sweep", "--rho-ratio", 8.342, "--edc", 0.97, "--shard", "3/3", "--csv", NEVER_WRITTEN]),
    (lambda: bk.sweep(St="1:2:2000lin", h_min="1e-5:1e-2:1000log", rho_ratio=8.342, e_dc=0.97),
     ["sweep", "--St", "1:2:2000lin", "--hmin", "1e-5:1e-2:1000log", "--rho-ratio", 8.342, "--edc", 0.97,
      "--csv", NEVER_WRITTEN]),
    (lambda: bk.infer_roughness(2.0, St=30), ["infer-roughness", "--eps", 2.0, "--St", 30]),
    (lambda: bk.uncertainty("edc=foo", St=58, rho_ratio=8.342, h_min=1e-4, e_dc=0.97),
     ["reduced", "--St", 58, "--rho-ratio", 8.342, "--hmin", 1e-4, "--edc", 0.97, "--uncertainty", "edc=foo"]),
])
def test_bad_arguments_raise_the_cli_message(call, flags):
    with pytest.raises(ValueError) as e:
        call()
    assert str(e.value) == cli_error(*flags)


def test_bad_arrays_raise_value_error():
    with pytest.raises(ValueError, match="gap"):
        bk.brenner_lambda(np.array([0.1, -1.0]))
    with pytest.raises(ValueError):
        bk.ehd(St=30, epsilon=2.0)
    with pytest.raises(ValueError, match="--St"):
        bk.sweep(St=[[1, 2], [3, 4]], rho_ratio=8.342, e_dc=0.97)


def test_read_run_returns_the_cfd_outputs(tmp_path):
    out = tmp_path / "run"
    cli("cfd", os.path.join(SRC, "tests/campaign/bounce-coarse.toml"), "--out", out, "--quiet")
    run = bk.read_run(out, pandas=False)
    assert run.summary == json.load(open(out / "summary.json"))
    expected = read_csv(out / "timeseries.csv")
    assert list(run.timeseries) == list(expected)
    for name, column in expected.items():
        assert np.array_equal(run.timeseries[name], column, equal_nan=True), name
    assert run.summary["status"] == "completed" and len(run.summary["bounces"]) >= 1
    assert any("bouncekit" in c for c in run.comments)
    with pytest.raises(ValueError, match="no timeseries.csv"):
        bk.read_run(tmp_path)
