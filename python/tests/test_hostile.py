"""No value of any key crashes the interpreter: a Run or a ConfigError."""
import pytest

import raisc

HOSTILE = [None, [], {}, "x", -1e308, 1e308, float("nan"), float("-inf"), True, 2 ** 70, -(2 ** 70), [1, [2]], {"a": 1}]


@pytest.mark.parametrize("controller", ["passive", "hosm", "lqr"])
def test_every_key_with_hostile_values(controller):
    keys = [k["path"] for k in raisc.keys(controller)]
    outcomes = {"run": 0, "refused": 0}
    for path in keys:
        for v in HOSTILE:
            try:
                r = raisc.simulate(set={"controller.type": controller, "simulation.duration": 1.5,
                                        "simulation.settle_time": 0.5, path: v})
                assert r.status in ("ok", "diverged", "invalid", "error")
                outcomes["run"] += 1
            except raisc.ConfigError:
                outcomes["refused"] += 1
    assert outcomes["refused"] > 0 and outcomes["run"] > 0


def test_hostile_workflow_keywords(tmp_path):
    for call in (lambda: raisc.tune("hosm", "B", swarm=[1, 2]), lambda: raisc.tune("hosm", "B", swarm=None, iterations="x"),
                 lambda: raisc.tune("hosm", 5), lambda: raisc.pareto(model="h2", objectives="nope"),
                 lambda: raisc.tune("nope"), lambda: raisc.run_study(tmp_path / "none.yaml"),
                 lambda: raisc.train_classifier(frame=-1), lambda: raisc.read_table(tmp_path / "none.csv"),
                 lambda: raisc.Problem("hosm", [], ), lambda: raisc.classify([1, 2, 3], float("nan"), method="iso_psd"),
                 lambda: raisc.classify("abc", 200.0, method="iso_psd", body="abc")):
        with pytest.raises(raisc.ConfigError):
            call()
