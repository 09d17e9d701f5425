"""simulate, simulate_many, keys, Config, ConfigError: the same numbers and messages as the CLI."""
import csv
import io
import multiprocessing
import os
import pickle
import signal
import subprocess
import threading
import time

import numpy as np
import pytest

import raisc


def cli(raisc_bin, *args):
    return subprocess.run([raisc_bin, *args], capture_output=True, text=True)


def cli_metrics(raisc_bin, *args):
    r = cli(raisc_bin, "simulate", *args, "--metrics", "-")
    assert r.returncode in (0, 3), r.stderr
    return next(csv.DictReader(io.StringIO(r.stdout)))


def same_digits(cli_text, value):
    """The CLI prints 9 significant digits: Python's value printed so must read the same."""
    return float(cli_text) == float(f"{value:.9g}")


@pytest.mark.parametrize("args,set", [
    ([], {}),
    (["--set", "controller.type=hosm", "--set", "road.class=C", "--set", "simulation.seed=7"],
     {"controller.type": "hosm", "road.class": "C", "simulation.seed": 7}),
    (["--set", "vehicle.layout=half", "--set", "controller.type=skyhook", "--set", "simulation.duration=3"],
     {"vehicle.layout": "half", "controller.type": "skyhook", "simulation.duration": 3}),
])
def test_metrics_equal_the_cli(raisc_bin, args, set):
    want = cli_metrics(raisc_bin, *args)
    run = raisc.simulate(set=set)
    assert run.status == want["status"]
    assert run.metrics, "no metrics"
    for name, value in run.metrics.items():
        assert same_digits(want[name], value), (name, want[name], value)
    assert (want["constraints_ok"] == "true") == run.constraints_ok
    assert run.road_seed == int(want["road_seed"], 0)


def test_preview_runs_as_the_cli_and_refuses_a_design_without_it(raisc_bin):
    """Road preview (docs/preview.md) through the package: the CLI's numbers, lanes equal to runs alone, and the
    CLI's refusal as a ConfigError naming the key."""
    set = {"controller.type": "lqr", "road.class": "C", "simulation.duration": 3.0, "preview.horizon_s": 0.2}
    want = cli_metrics(raisc_bin, *[a for k, v in set.items() for a in ("--set", f"{k}={v}")])
    run = raisc.simulate(set=set)
    for name, value in run.metrics.items():
        assert same_digits(want[name], value), (name, want[name], value)
    many = raisc.simulate_many([{"simulation": {"seed": s}} for s in (1, 2, 3)], threads=2, set=set)
    alone = [raisc.simulate({"simulation": {"seed": s}}, set=set) for s in (1, 2, 3)]
    assert [m.metrics for m in many] == [a.metrics for a in alone]
    assert raisc.simulate(set={**set, "preview.horizon_s": 0.0}).metrics["rms_body_acc_m_s2"] > run.metrics["rms_body_acc_m_s2"]
    with pytest.raises(raisc.ConfigError, match="preview.horizon_s = 0.2: controller skyhook cannot use road preview"):
        raisc.simulate(set={**set, "controller.type": "skyhook"})


def test_config_dict_and_config_agree():
    cfg = {"road": {"type": "iso", "class": "B"}, "simulation": {"duration": 2.0, "seed": 3},
           "controller": {"type": "lqr"}}
    a = raisc.simulate(cfg)
    b = raisc.simulate(raisc.Config(cfg))
    c = raisc.simulate(set={"road.class": "B", "simulation.duration": 2.0, "simulation.seed": 3, "controller.type": "lqr"})
    assert a.metrics == b.metrics == c.metrics
    assert raisc.Config(cfg)["controller.type"] == "lqr"


def test_simulate_many_is_simulate_and_faster():
    configs = [{"road": {"class": cls}, "simulation": {"seed": s, "duration": 4.0}, "controller": {"type": "hosm"}}
               for cls in "ABC" for s in range(6)]
    t0 = time.perf_counter()
    one = [raisc.simulate(c) for c in configs]
    loop = time.perf_counter() - t0
    best = float("inf")
    for _ in range(3):
        t0 = time.perf_counter()
        many = raisc.simulate_many(configs, threads=2)
        best = min(best, time.perf_counter() - t0)
    for a, b in zip(one, many):
        assert a.status == b.status and a.metrics == b.metrics and a.road_seed == b.road_seed
    print(f"simulate_many: {len(configs)} runs in {best:.3f} s, a Python loop {loop:.3f} s: {loop / best:.2f}x")
    assert loop / best >= 1.7


def test_trace_shares_memory_with_the_run(raisc_bin, tmp_path):
    run = raisc.simulate(set={"simulation.duration": 2.0}, trace=True)
    tr = run.trace
    acc = tr["body_acc_m_s2"]
    assert acc.base is run and not acc.flags.owndata
    assert np.shares_memory(acc, run.trace["body_acc_m_s2"])
    # the same values as the CLI's trace (10 digits)
    path = tmp_path / "t.csv"
    assert cli(raisc_bin, "simulate", "--set", "simulation.duration=2", "--trace", str(path), "--metrics", str(tmp_path / "m.csv")).returncode == 0
    rows = list(csv.DictReader(open(path)))
    assert len(rows) == len(acc)
    for k in (0, len(rows) // 2, len(rows) - 1):
        assert float(rows[k]["body_acc_m_s2"]) == float(f"{acc[k]:.10g}")
        assert rows[k]["true_class"].encode() == tr["true_class"][k]
    del run, tr
    assert np.isfinite(acc).all()  # the arrays keep the run alive


def test_pickle_round_trips():
    run = raisc.simulate(set={"simulation.duration": 2.0}, trace=True)
    back = pickle.loads(pickle.dumps(run))
    assert back.metrics == run.metrics and back.status == run.status
    assert np.array_equal(back.trace["stroke_m"], run.trace["stroke_m"])
    cfg = raisc.Config(set={"controller.type": "skyhook"})
    assert pickle.loads(pickle.dumps(cfg)) == cfg


def test_a_pool_maps_over_configurations():
    configs = [raisc.Config(set={"simulation.seed": s, "simulation.duration": 2.0}) for s in range(4)]
    with multiprocessing.get_context("spawn").Pool(2) as pool:
        runs = pool.map(raisc.simulate, configs)
    for c, r in zip(configs, runs):
        assert r.metrics == raisc.simulate(c).metrics


def test_config_errors_have_the_cli_text(raisc_bin, tmp_path):
    r = cli(raisc_bin, "simulate", "--set", "vehicle.sprng_mass=350")
    assert r.returncode == 2
    want = r.stderr.strip().removeprefix("raisc: error: ")
    with pytest.raises(raisc.ConfigError) as e:
        raisc.simulate(set={"vehicle.sprng_mass": 350})
    assert str(e.value) == want
    assert isinstance(e.value, ValueError)
    bad = tmp_path / "bad.yaml"
    bad.write_text("vehicle:\n  sprung_mass: -3\n")
    r = cli(raisc_bin, "simulate", "--config", str(bad))
    with pytest.raises(raisc.ConfigError) as e:
        raisc.simulate(str(bad))
    assert str(e.value) == r.stderr.strip().removeprefix("raisc: error: ")
    with pytest.raises(raisc.ConfigError, match="config: unknown key .vehicle.sprng_mass"):
        raisc.simulate({"vehicle": {"sprng_mass": 1}})


@pytest.mark.parametrize("call", [
    lambda: raisc.simulate(42),
    lambda: raisc.simulate(set=[1, 2]),
    lambda: raisc.simulate(set={1: 2}),
    lambda: raisc.simulate(set={"vehicle.sprung_mass": object()}),
    lambda: raisc.simulate(set={"vehicle.sprung_mass": float("nan")}),
    lambda: raisc.simulate(set={"simulation.duration": 1e12}),
    lambda: raisc.simulate({"vehicle": [1, 2]}),
    lambda: raisc.simulate("/nonexistent/config.yaml"),
    lambda: raisc.simulate_many([{}, {"road": {"class": "Z"}}]),
    lambda: raisc.simulate_many([{}], threads=-1),
    lambda: raisc.keys(stage="nope"),
    lambda: raisc.keys(controller="nope"),
])
def test_bad_input_is_a_config_error(call):
    with pytest.raises(raisc.ConfigError):
        call()


def test_keys_are_the_cli_keys(raisc_bin):
    lines = cli(raisc_bin, "keys", "--controller", "hosm").stdout.strip().splitlines()
    keys = raisc.keys("hosm")
    assert [k["path"] for k in keys] == [l.split()[0] for l in lines]
    mass = next(k for k in keys if k["path"] == "vehicle.sprung_mass")
    assert mass["unit"] == "kg" and isinstance(mass["default"], float)
    tune = raisc.keys(stage="tune")
    assert any(k["key"] == "swarm" and k["flag"] == "--swarm" and k["default"] == 20 for k in tune)


def test_ctrl_c_stops_a_long_call():
    # about 40 s of work on 2 threads: stopped within a second of the signal
    configs = [{"simulation": {"seed": s, "duration": 400.0}} for s in range(64)]
    timer = threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT))
    t0 = time.perf_counter()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        raisc.simulate_many(configs, threads=2)
    stopped = time.perf_counter() - t0
    assert stopped < 2.0, stopped
    # and a single long run
    timer = threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT))
    t0 = time.perf_counter()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        raisc.simulate(set={"simulation.duration": 3000.0})  # about 6 s alone
    assert time.perf_counter() - t0 < 2.0
    # the next call runs normally
    assert raisc.simulate(set={"simulation.duration": 2.0}).status == "ok"


def test_a_python_call_costs_at_most_5_percent_more_than_the_run_in_cpp(source):
    """tests/bench/bench_python.py's measurement: the fastest of 9 interleaved calls each."""
    import importlib.util
    spec = importlib.util.spec_from_file_location("bench_python", source / "tests" / "bench" / "bench_python.py")
    bench = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(bench)
    for attempt in range(3):  # fastest of 9 each; measured again when other work on the machine got in the way
        py, cpp = bench.overhead(9)
        print(f"a 10 s run: Python {py * 1e3:.3f} ms, C++ {cpp * 1e3:.3f} ms: {100 * (py / cpp - 1):+.2f} %")
        if py <= 1.05 * cpp:
            break
    assert py <= 1.05 * cpp
