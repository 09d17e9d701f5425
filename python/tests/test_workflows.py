"""Problem, the workflows and tables: the CLI's files and numbers."""
import csv
import filecmp
import io
import pickle
import subprocess

import numpy as np
import pytest

import raisc

QUICK_TUNE = dict(swarm=4, iterations=2, held_out=1, seed=3)


def cli(raisc_bin, *args):
    r = subprocess.run([raisc_bin, *map(str, args)], capture_output=True, text=True)
    assert r.returncode in (0, 3), r.stderr
    return r


def test_problem_protocol_and_batch_equals_points():
    p = raisc.Problem("hosm", "B", set={"simulation.duration": 2.0}, realisations=2)
    lo, hi = p.get_bounds()
    ranges = {k["path"].split(".")[-1]: k for k in raisc.keys("hosm") if k["path"].startswith("controller.")}
    assert p.names == ["kappa1", "kappa2", "beta1", "beta2"] and all(n in ranges for n in p.names)
    assert p.get_nobj() == 1 and p.get_nic() == 3 and p.get_nec() == 0 and p.has_batch_fitness()
    rng = np.random.default_rng(1)
    pts = lo + (np.array(hi) - lo) * rng.random((6, p.dimension))
    batch = p.batch_fitness(pts.ravel()).reshape(6, -1)
    for x, f in zip(pts, batch):
        assert np.array_equal(p.fitness(x), f)
    assert np.array_equal(p.objective(pts.T, axis=0), batch[:, 0])
    assert np.array_equal(p.constraints(pts), batch[:, 1:])
    q = pickle.loads(pickle.dumps(p))
    assert np.array_equal(q.fitness(pts[0]), batch[0])


def test_problem_objective_is_the_tunings(tmp_path):
    """The objective of the tuned gains is what raisc tune reports for them."""
    res = raisc.tune("hosm", "A", set={"simulation.duration": 2.0}, out=tmp_path, realisations=2, **QUICK_TUNE)
    gains = res.gains_of("A")
    p = raisc.Problem("hosm", "A", set={"simulation.duration": 2.0}, realisations=2, seed=3)
    f = p.fitness([gains[n] for n in p.names])
    assert f[0] == pytest.approx(float(res.table["objective"][0]), rel=1e-8)


def test_problem_bad_input():
    with pytest.raises(raisc.ConfigError, match="an option of the optimiser"):
        raisc.Problem("hosm", "B", swarm=10)
    with pytest.raises(raisc.ConfigError, match="has no tuned gains"):
        raisc.Problem("passive", "B")
    with pytest.raises(raisc.ConfigError):
        raisc.Problem("hosm", "Q")
    with pytest.raises(raisc.ConfigError, match="--realisations 0"):
        raisc.Problem("hosm", "B", realisations=0)
    p = raisc.Problem("hosm", "B", set={"simulation.duration": 2.0})
    with pytest.raises(raisc.ConfigError):
        p.fitness([1.0, 2.0])
    with pytest.raises(raisc.ConfigError):
        p.fitness([np.nan, 1, 1, 1])


def test_tune_writes_the_clis_files(raisc_bin, tmp_path):
    py_out, cli_out = tmp_path / "py", tmp_path / "cli"
    res = raisc.tune("hosm", ["A", "B"], set={"simulation.duration": 2.0}, out=py_out, **QUICK_TUNE)
    cli_out.mkdir()
    cli(raisc_bin, "tune", "--controller", "hosm", "--road", "A,B", "--duration", 2, "--swarm", 4, "--iterations", 2,
        "--held-out", 1, "--tune-seed", 3, "--display", "off", "--out", cli_out / "controller_db.yaml",
        "--metrics", cli_out / "tune.csv", "--log", cli_out / "tune_log.csv", "--table", cli_out / "tune_gains.csv")
    for f in ("tune.csv", "tune_log.csv", "tune_gains.csv"):
        assert filecmp.cmp(py_out / f, cli_out / f, shallow=False), f
    strip = lambda t: [l for l in t.splitlines() if not any(k in l for k in ("command:", "time_utc:", "threads:"))]
    assert strip((py_out / "controller_db.yaml").read_text()) == strip((cli_out / "controller_db.yaml").read_text())
    assert (py_out / "tune.csv.json").exists()
    assert set(res.database["sets"]) == {"A", "B"} and res.table.rows == 2
    back = pickle.loads(pickle.dumps(res))
    assert back.gains_of("B") == res.gains_of("B")
    with pytest.raises(raisc.ConfigError, match="did you mean swarm"):
        raisc.tune("hosm", "B", swam=3)


def test_pareto_reference_front(tmp_path):
    res = raisc.pareto(model="h2", roads="C", out=tmp_path, objectives=["rms_body_acc", "sigma3_tire_load_ratio"])
    assert res.front.rows > 0 and res.summary.rows == 1
    assert (tmp_path / "pareto_front.csv.json").exists()


def test_classify_equals_the_cli(raisc_bin, source, tmp_path):
    model = source / "results" / "paper" / "classifier_lambda_1.yaml"
    run = raisc.simulate(set={"simulation.duration": 12.0, "road.class": "B", "simulation.trace_decimation": 50},
                         trace=True)
    tr = run.trace
    trace = tmp_path / "trace.csv"
    with open(trace, "w") as f:
        f.write("t_s,wheel_acc_m_s2\n")
        for t, a in zip(tr["t_s"], tr["wheel_acc_m_s2"]):
            f.write(f"{t!r},{a!r}\n")
    want = list(csv.DictReader(io.StringIO(cli(raisc_bin, "classify", "--model", model, "--in", trace).stdout)))
    got = raisc.classify(tr["wheel_acc_m_s2"], 200.0, model=model)
    assert len(want) == got.rows > 0
    for k, row in enumerate(want):
        assert row["class"] == got["class"][k] and row["status"] == got["status"][k]
        for c in ("A", "B", "C"):
            if row["p_" + c]:
                assert float(row["p_" + c]) == float(f"{got['p_' + c][k]:.6g}")
    m = raisc.ClassifierModel.load(model)
    assert pickle.loads(pickle.dumps(m)).yaml == m.yaml
    again = raisc.classify(tr["wheel_acc_m_s2"], 200.0, model=m)
    assert list(again["class"]) == list(got["class"])
    iso = raisc.classify(tr["wheel_acc_m_s2"], 200.0, method="iso_psd", body=tr["body_acc_m_s2"], speed_kmh=40)
    assert iso.rows > 0
    with pytest.raises(raisc.ConfigError, match="below the classifier"):
        raisc.classify(tr["wheel_acc_m_s2"], 50.0, model=model)
    with pytest.raises(raisc.ConfigError, match="exactly one"):
        raisc.classify(tr["wheel_acc_m_s2"], 200.0)
    with pytest.raises(raisc.ConfigError, match="finite"):
        raisc.classify(np.full(1000, np.nan), 200.0, model=model)


def test_fit_actuator_equals_the_cli(raisc_bin, tmp_path):
    data = tmp_path / "bench.csv"
    cli(raisc_bin, "bench-data", "--out", data, "--record", 2, "--noise", 0.01)
    rec = raisc.read_table(data, pandas=False)
    res = raisc.fit_actuator(rec["time_s"], rec["valve_command_m"], rec["piston_velocity_m_s"], rec["force_N"],
                             out=tmp_path / "py")
    cli(raisc_bin, "fit-actuator", "--data", data, "--report", tmp_path / "report.csv", "--out", tmp_path / "act.yaml")
    want = raisc.read_table(tmp_path / "report.csv", pandas=False)
    assert list(want["fitted"]) == list(res.report["fitted"])
    assert res.ok and set(res.fitted) == {"alpha", "C_tp", "Cd_w"}
    assert raisc.simulate({"actuator": res.actuator["actuator"]}, set={"simulation.duration": 2.0}).status == "ok"
    assert pickle.loads(pickle.dumps(res)).fitted == res.fitted
    t = rec["time_s"].copy()
    t[10] = t[9]
    with pytest.raises(raisc.ConfigError, match=r"time\[10\].*strictly increasing"):
        raisc.fit_actuator(t, rec["valve_command_m"], rec["piston_velocity_m_s"], rec["force_N"])
    with pytest.raises(raisc.ConfigError, match="differ in length"):
        raisc.fit_actuator(t[:-1], rec["valve_command_m"], rec["piston_velocity_m_s"], rec["force_N"])
    with pytest.raises(raisc.ConfigError, match="unknown option"):
        raisc.fit_actuator(t, t, t, t, swarm=3)


STUDY = """raisc: study
name: py_small
seed: 4
base:
  simulation: {duration: 1.5}
stages:
  - name: passive
    set: {controller.type: passive}
    sweep: {grid: {road.class: [A, B]}}
    summary: true
"""


def test_run_study_writes_the_clis_tables(raisc_bin, tmp_path):
    study = tmp_path / "s.yaml"
    study.write_text(STUDY)
    res = raisc.run_study(study, out=tmp_path / "py")
    cli(raisc_bin, "run", study, "--out", tmp_path / "cli")
    assert res.ok and [s["name"] for s in res.stages] == ["passive"]
    assert filecmp.cmp(tmp_path / "py" / "passive.csv", tmp_path / "cli" / "passive.csv", shallow=False)
    t = res.table("passive", pandas=False)
    assert t.rows == 2
    again = raisc.run_study(study, out=tmp_path / "py")
    assert again.stages[0]["cached"]


def test_read_table_units_and_provenance(source):
    t = raisc.read_table(source / "results" / "paper" / "classifier.csv", pandas=False)
    assert t.provenance and "git_commit" in t.provenance
    m = raisc.simulate(set={"simulation.duration": 2.0})
    assert raisc.column_unit("rms_body_acc_m_s2") == "m/s^2" and raisc.column_unit("max_tire_load_ratio") == ""
    assert raisc.column_unit("rms_pitch_acc_rad_s2") == "rad/s^2" and raisc.column_unit("speed_kmh") == "km/h"
    assert m.metrics
    try:
        import pandas  # noqa: F401
    except ImportError:
        pytest.skip("pandas is not installed (python3-pandas): the DataFrame path is not checked")
    df = raisc.read_table(source / "results" / "paper" / "classifier.csv")
    assert df.attrs["provenance"] == t.provenance and list(df.columns) == list(t.keys())


def test_ctrl_c_stops_a_tuning_and_writes_nothing(tmp_path):
    import os
    import signal
    import threading
    import time
    timer = threading.Timer(0.4, lambda: os.kill(os.getpid(), signal.SIGINT))
    t0 = time.perf_counter()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        raisc.tune("hosm", ["A", "B"], out=tmp_path / "t", swarm=40, iterations=200, held_out=1)
    assert time.perf_counter() - t0 < 3.0
    assert not (tmp_path / "t").exists()  # the directory it made is gone, no file was committed


def test_pygmo_solves_the_problem_where_installed():
    pg = pytest.importorskip("pygmo", reason="pygmo is not installed (not a Debian package): the protocol is checked above")
    prob = pg.problem(raisc.Problem("hosm", "B", set={"simulation.duration": 2.0}))
    algo = pg.algorithm(pg.cstrs_self_adaptive(iters=2, algo=pg.de(gen=1)))
    pop = algo.evolve(pg.population(prob, size=8, b=pg.bfe()))
    assert len(pop.champion_x) == 4


def test_train_classifier_gives_a_model_that_classifies_and_pickles(tmp_path):
    m = raisc.train_classifier(out=tmp_path, train_duration=20, test_duration=6, validation_segment=3, seed=2)
    assert m.model["raisc"] == "road_classifier" and m.scores.rows > 0 and (tmp_path / "classifier.yaml.json").exists()
    back = pickle.loads(pickle.dumps(m))
    run = raisc.simulate(set={"simulation.duration": 8.0, "road.class": "A", "simulation.trace_decimation": 50}, trace=True)
    frames = raisc.classify(run.trace["wheel_acc_m_s2"], 200.0, model=back)
    assert frames.rows > 0 and "ok" in set(frames["status"])
    with pytest.raises(raisc.ConfigError, match="--frame"):
        raisc.train_classifier(frame=-1)
