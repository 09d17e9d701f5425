"""Every figure raisc draws, in one place and one style (docs/report.md).

Each figure is drawn from a study directory's tables alone (so it works on a
directory copied from a cluster) by a function that returns a matplotlib
Figure; ``catalogue(d)`` lists those whose tables are there. The HTML report
(raisc.report) inlines them as SVG; ``write_pngs`` writes them as PNG files
(scripts/plot_*.py are thin callers of it).

The style: one font size for every text at the printed width (the figures
are drawn at their printed size, 9 in wide at most), the Okabe-Ito colours
(distinguishable with the common colour-vision deficiencies) with a marker
and a line style per series, so that a grayscale print still tells them
apart.
"""
import csv
import glob
import math
import os
import re

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from cycler import cycler  # noqa: E402

from . import _raisc as _core  # noqa: E402

# Okabe & Ito (2008), "Color universal design": black first, then by luminance contrast.
COLOURS = ["#000000", "#E69F00", "#56B4E9", "#009E73", "#0072B2", "#D55E00", "#CC79A7", "#F0E442"]
MARKERS = ["o", "s", "^", "D", "v", "P", "X", "*"]
LINES = ["-", "--", "-.", ":", (0, (5, 1)), (0, (3, 1, 1, 1)), (0, (1, 1)), (0, (5, 2, 1, 2))]
HATCHES = ["", "//", "..", "xx", "\\\\", "++", "oo", "--"]
STYLE = {
    "font.size": 8.5, "axes.titlesize": 9, "axes.labelsize": 8.5, "legend.fontsize": 7.5, "xtick.labelsize": 7.5,
    "ytick.labelsize": 7.5, "axes.prop_cycle": cycler(color=COLOURS) + cycler(marker=MARKERS) + cycler(linestyle=LINES),
    "lines.markersize": 3.5, "lines.linewidth": 1.0, "axes.grid": True, "grid.alpha": 0.3, "svg.fonttype": "none",
    "figure.dpi": 100, "savefig.bbox": "tight", "path.simplify": True,
}
PAPER_MARK = {"marker": "D", "markersize": 4, "markerfacecolor": "white", "markeredgecolor": "black", "color": "black"}
WIDTH = 9.0  # inches: the widest figure, the report's and a printed page's width


def series(i):
    """The colour, marker, line style and hatch of series i (bars use the hatch)."""
    k = i % len(COLOURS)
    return {"color": COLOURS[k], "marker": MARKERS[k], "linestyle": LINES[k], "hatch": HATCHES[k]}


def rows(d, name):
    """The rows of table `name` of d as dicts of text, by raisc's own CSV rule (a row cut short is refused)."""
    header, body = _core._read_text(os.path.join(d, name))
    return [dict(zip(header, r)) for r in body]


def num(x):
    try:
        return float(x)
    except (TypeError, ValueError):
        return float("nan")


def _figure(w, h, *args, **kw):
    with plt.rc_context(STYLE):
        return plt.subplots(*args, figsize=(min(w, WIDTH), h), constrained_layout=True, **kw)


def _bar(ax, x, y, w, i, label, yerr=None):
    s = series(i)
    ax.bar(x, y, w, yerr=yerr, label=label, color=s["color"], hatch=s["hatch"], edgecolor="0.25", linewidth=0.4,
           capsize=2, error_kw={"elinewidth": 0.6})


# -- the paper study (studies/paper.yaml) ------------------------------------

def table4(d):
    r = rows(d, "table4.csv")
    ctrls = list(dict.fromkeys(x["controller"] for x in r))
    roads = list(dict.fromkeys(x["road"] for x in r))
    fig, ax = _figure(9, 3.6)
    w = 0.8 / len(ctrls)
    for i, c in enumerate(ctrls):
        sel = [next(x for x in r if x["controller"] == c and x["road"] == rd) for rd in roads]
        xs = [k + i * w for k in range(len(roads))]
        _bar(ax, xs, [num(x["rms_body_acc_m_s2"]) for x in sel], w, i, c, [num(x["rms_body_acc_m_s2_ci95"]) for x in sel])
        if "paper_rms_body_acc_m_s2" in r[0]:
            ax.plot(xs, [num(x["paper_rms_body_acc_m_s2"]) for x in sel], linestyle="none", label="paper" if i == 0 else None,
                    **PAPER_MARK)
    ax.set_xticks([k + 0.4 - w / 2 for k in range(len(roads))], roads)
    ax.set_ylabel("RMS body acceleration [m/s$^2$]")
    ax.set_title("Table 4: ours (bars, 95 % CI) and the paper's (white diamonds)")
    ax.legend(ncol=4)
    return fig


def table5(d):
    r = rows(d, "table5.csv")
    labels = list(dict.fromkeys((x["parameter"], x["uncertainty"]) for x in r))
    roads = list(dict.fromkeys(x["road"] for x in r))
    fig, ax = _figure(9, 4.2)
    w = 0.8 / len(roads)
    for i, road in enumerate(roads):
        sel = [next(x for x in r if (x["parameter"], x["uncertainty"]) == l and x["road"] == road) for l in labels]
        xs = [k + i * w for k in range(len(labels))]
        _bar(ax, xs, [num(x["decrease_pct"]) for x in sel], w, i + 1, f"ours {road}", [num(x["decrease_pct_ci95"]) for x in sel])
        ax.plot(xs, [num(x["paper_decrease_pct"]) for x in sel], linestyle="none", label="paper" if i == 0 else None,
                **PAPER_MARK)
    # The noise rows reach -3000 %: a symmetric log axis keeps the +-50 % rows readable.
    ax.set_yscale("symlog", linthresh=50, linscale=3)
    ax.axhline(0, color="k", lw=0.5)
    ax.set_xticks([k + 0.4 - w / 2 for k in range(len(labels))], [f"{p}\n{u}" for p, u in labels], fontsize=6, rotation=90)
    ax.set_ylabel("% decrease of RMS body acceleration\n(symlog, linear within +-50 %)")
    ax.set_title("Table 5: RAISC under uncertainty and sensor noise (white diamonds: the paper's)")
    ax.legend(ncol=4)
    return fig


def table2(d):
    r = rows(d, "table2.csv")
    params = list(dict.fromkeys(x["parameter"] for x in r))
    fig, axes = _figure(9, 2.6, 1, len(params), squeeze=False)
    for ax, p in zip(axes[0], params):
        sel = [x for x in r if x["parameter"] == p]
        _bar(ax, [k - 0.2 for k in range(len(sel))], [num(x["ours"]) for x in sel], 0.4, 1, "ours")
        _bar(ax, [k + 0.2 for k in range(len(sel))], [num(x["paper"]) for x in sel], 0.4, 2, "paper")
        ax.set_xticks(range(len(sel)), [x["road"] for x in sel])
        ax.set_title(p)
    axes[0][0].legend()
    return fig


def fig6a(d):
    r = rows(d, "fig6a_insensitive_index.csv")
    fig, ax = _figure(9, 3.2)
    i = 0
    for sig in ("wheel_acc", "body_acc"):
        for road in sorted({x["road"] for x in r}):
            sel = [x for x in r if x["signal"] == sig and x["road"] == road and num(x["theta"]) >= 0]
            s = series(i)
            ax.semilogy([(num(x["f_lo_hz"]) + num(x["f_hi_hz"])) / 2 for x in sel], [max(num(x["theta"]), 1e-6) for x in sel],
                        color=s["color"], marker=s["marker"], linestyle=s["linestyle"], label=f"{sig} {road}")
            i += 1
    ax.set_xlabel("band centre [Hz]")
    ax.set_ylabel("insensitive index theta")
    ax.set_title("Fig 6a: insensitive index per wavelet-packet band")
    ax.legend(ncol=2)
    return fig


def roc(d, name="fig6b_roc.csv", title="Fig 6b: one-vs-rest ROC (testing)"):
    r = rows(d, name)
    fig, ax = _figure(3.8, 3.6)
    for i, c in enumerate(dict.fromkeys(x["class"] for x in r)):
        sel = sorted([x for x in r if x["class"] == c], key=lambda x: (num(x["fpr"]), num(x["tpr"])))
        fpr = [0.0] + [num(x["fpr"]) for x in sel] + [1.0]
        tpr = [0.0] + [num(x["tpr"]) for x in sel] + [1.0]
        auc = sum((fpr[k + 1] - fpr[k]) * (tpr[k + 1] + tpr[k]) / 2 for k in range(len(fpr) - 1))  # trapezoids
        s = series(i)
        ax.plot(fpr[1:-1], tpr[1:-1], color=s["color"], marker=s["marker"], linestyle=s["linestyle"], label=f"{c} (AUC {auc:.3f})")
    ax.plot([0, 1], [0, 1], "k:", marker="none")
    ax.set_xlabel("false positive rate")
    ax.set_ylabel("true positive rate")
    ax.set_title(title)
    ax.legend()
    return fig


def fig9a(d):
    a = rows(d, "fig9a_interval.csv")
    fig, ax = _figure(4.4, 3.2)
    ax.plot([num(x["lambda_s"]) for x in a], [num(x["f_score_testing"]) for x in a], label="testing", **_line(1))
    ax.plot([num(x["lambda_s"]) for x in a], [num(x["f_score_validation"]) for x in a], label="validation", **_line(2))
    paper = [x for x in a if x.get("paper_f_score")]
    ax.plot([num(x["lambda_s"]) for x in paper], [num(x["paper_f_score"]) for x in paper], "k*", markersize=9,
            linestyle="none", label="paper")
    ax.set_xlabel("classification interval lambda [s]")
    ax.set_ylabel("F-score")
    ax.set_title("Fig 9a: F-score against the interval")
    ax.legend()
    return fig


def _line(i):
    s = series(i)
    return {"color": s["color"], "marker": s["marker"], "linestyle": s["linestyle"]}


def fig9b(d):
    b = rows(d, "fig9b_features.csv")
    cases = list(dict.fromkeys(x["feature_case"] for x in b))
    fig, ax = _figure(5.0, 3.2)
    classes = list(dict.fromkeys(x["road"] for x in b))
    for i, cs in enumerate(cases):
        sel = [x for x in b if x["feature_case"] == cs]
        _bar(ax, [k + i * 0.27 for k in range(len(sel))], [num(x["f1"]) for x in sel], 0.27, i + 1, cs)
    ax.set_xticks([k + 0.27 for k in range(len(classes))], classes)
    ax.set_xlabel("road class")
    ax.set_ylabel("F1 (testing)")
    ax.set_title("Fig 9b: feature cases")
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0))  # off the bars
    return fig


def fig10(d):
    r = rows(d, "fig10_psd.csv")
    roads = list(dict.fromkeys(x["road"] for x in r))
    ctrls = list(dict.fromkeys(x["controller"] for x in r))
    fig, axes = _figure(9, 3.2, 1, len(roads), squeeze=False, sharey=True)
    for ax, road in zip(axes[0], roads):
        for i, c in enumerate(ctrls):
            sel = [x for x in r if x["controller"] == c and x["road"] == road]
            s = series(i)
            ax.loglog([num(x["frequency_hz"]) for x in sel], [num(x["psd_m2_s4_per_hz"]) for x in sel], label=c,
                      color=s["color"], linestyle=s["linestyle"], marker="none")
        ax.set_title(f"Fig 10: class {road}")
        ax.set_xlabel("frequency [Hz]")
    axes[0][0].set_ylabel("PSD of body acceleration [(m/s$^2$)$^2$/Hz]")
    axes[0][0].legend()
    return fig


def fig7_8(d, points=2500):
    r = rows(d, "fig7_8_traces.csv")
    step = max(1, len(r) // points)  # what the printed width resolves; the CSV has every sample
    r = r[::step]
    t = [num(x["t_s"]) for x in r]
    fig, axes = _figure(9, 7.5, 5, 1, sharex=True)
    axes[0].plot(t, [ord(x["true_class"]) - 65 for x in r], label="true", color=COLOURS[0], marker="none")
    axes[0].plot(t, [ord(x["estimated_class"]) - 65 for x in r], label="estimated", color=COLOURS[1], linestyle="--",
                 marker="none")
    axes[0].set_yticks([0, 1, 2], ["A", "B", "C"])
    axes[0].legend()
    axes[0].set_title("Figs 7-8: RAISC on the A-B-C validation run")
    limits = {"stroke_m": 0.08, "force_N": 1500.0, "tire_load_ratio": 1.0}
    for ax, key, lab in zip(axes[1:], ["body_acc_m_s2", "stroke_m", "force_N", "tire_load_ratio"],
                            ["body acc [m/s$^2$]", "stroke [m]", "F_a [N]", "S_c [-]"]):
        ax.plot(t, [num(x[key]) for x in r], lw=0.6, color=COLOURS[4], marker="none")
        ax.set_ylabel(lab)
        if key in limits:
            ax.axhline(limits[key], color=COLOURS[5], lw=0.6, linestyle="--")
            if key != "tire_load_ratio":
                ax.axhline(-limits[key], color=COLOURS[5], lw=0.6, linestyle="--")
    axes[4].set_xlabel("t [s]")
    return fig


# -- Pareto fronts (studies/pareto.yaml) -------------------------------------

def _front_groups(d):
    groups = {}
    for path in sorted(glob.glob(os.path.join(d, "front_*.csv"))):
        m = re.match(r"front_(.+)_([a-z0-9]+)\.csv$", os.path.basename(path))
        if not m or path.endswith(("_summary.csv", "_log.csv")):
            continue
        groups.setdefault(m.group(1), []).append((m.group(2), path))
    return groups


def pareto(d, pair):
    fronts = _front_groups(d)[pair]
    rows0 = rows(d, os.path.basename(fronts[0][1]))
    objectives = [k for k in rows0[0].keys() if k not in ("controller", "road", "point")][:2]
    summaries = {design: rows(d, os.path.basename(p).replace(".csv", "_summary.csv")) for design, p in fronts}
    roads = sorted({s["road"] for ss in summaries.values() for s in ss})
    fig, axes = _figure(3.0 * len(roads), 3.2, 1, len(roads), squeeze=False)
    for ax, road in zip(axes[0], roads):
        passive = None
        for i, (design, path) in enumerate(fronts):
            pts = sorted([x for x in rows(d, os.path.basename(path)) if x["road"] == road], key=lambda x: num(x[objectives[0]]))
            s = next(x for x in summaries[design] if x["road"] == road)
            label = "%s (HV %.3g)" % ("H2 reference" if design == "h2" else design, num(s["hypervolume"]))
            st = {"color": "k", "marker": "none", "linestyle": "-"} if design == "h2" else _line(i + 1)
            ax.plot([num(x[objectives[1]]) for x in pts], [num(x[objectives[0]]) for x in pts], label=label, **st)
            if design != "h2" and s.get("passive_" + objectives[0]):
                passive = (num(s["passive_" + objectives[1]]), num(s["passive_" + objectives[0]]))
        if passive:
            ax.plot(*passive, "k*", markersize=10, linestyle="none", label="passive")
        ax.set_title(f"class {road}")
        ax.set_xlabel(objectives[1])
        ax.set_ylabel(objectives[0])
        ax.legend(fontsize=6.5)
    return fig


# -- the classifier-robustness grid ------------------------------------------

def robustness(d, name):
    r = rows(d, name)
    methods = list(dict.fromkeys(x["method"] for x in r))
    cells = list(dict.fromkeys((x["controller"], x["speed_kmh"]) for x in r))
    classes = list(dict.fromkeys(x["road_class"] for x in r))
    fig, axes = _figure(4.2 * len(methods), 0.28 * len(cells) + 1.5, 1, len(methods), squeeze=False)
    for ax, m in zip(axes[0], methods):
        grid = np.full((len(cells), len(classes)), np.nan)
        lifted = np.zeros((len(cells), len(classes)), dtype=bool)
        for x in r:
            if x["method"] != m or x["fraction_right"] == "":
                continue
            i, j = cells.index((x["controller"], x["speed_kmh"])), classes.index(x["road_class"])
            grid[i, j] = float(x["fraction_right"])
            lifted[i, j] = num(x["run_max_tire_load_ratio"]) >= 1
        cmap = plt.get_cmap("cividis").copy()  # monotone in lightness: survives grayscale and colour blindness
        cmap.set_bad("0.85")
        ax.imshow(np.ma.masked_invalid(grid), cmap=cmap, vmin=0.5, vmax=1.0, aspect="auto")
        ax.grid(False)
        for i in range(len(cells)):
            for j in range(len(classes)):
                v = grid[i, j]
                ax.text(j, i, "failed" if np.isnan(v) else f"{100 * v:.0f}" + ("*" if lifted[i, j] else ""), ha="center",
                        va="center", fontsize=6.5, color="k" if np.isnan(v) or v > 0.75 else "w")
        ax.set_xticks(range(len(classes)), classes)
        ax.set_yticks(range(len(cells)), [f"{c} @ {s} km/h" for c, s in cells], fontsize=6.5)
        ax.set_title(f"{m}: % of frames right\n(* the run's S_c >= 1)")
        ax.set_xlabel("road class")
    return fig


def robustness_tables(d):
    out = []
    for p in sorted(glob.glob(os.path.join(d, "*.csv"))):
        with open(p) as f:
            if f.readline().startswith("method,controller,speed_kmh,road_class"):
                out.append(os.path.basename(p))
    return out


# -- sensor sweeps (studies/examples/sensor_noise.yaml, sensor_timing.yaml) --

SWEEPS = {
    "decrease": {"passive": "passive", "designs": ["hosm_direct", "hosm_kalman", "hosm_levant", "hosm_kalman_tuned",
                                                    "skyhook_kalman"],
                 "column": "sensors_stroke_noise", "key": "stroke_noise_m", "zero_at": 3e-6, "log": True,
                 "xlabel": "stroke sensor noise, standard deviation [m] (leftmost point: 0)"},
    "decrease_delay": {"passive": "passive_delay", "designs": ["hosm_delay", "skyhook_delay"],
                       "column": "sensors_body_acc_delay_s", "key": "delay_s", "zero_at": 0.0, "log": False,
                       "xlabel": "transport delay on every sensor [s] (the Kalman filter told of it)"},
    "decrease_rate": {"passive": "passive_rate", "designs": ["hosm_rate", "skyhook_rate"],
                      "column": "sensors_body_acc_sample_rate_hz", "key": "sample_rate_hz", "zero_at": 5000.0, "log": True,
                      "xlabel": "every sensor's own sample rate [Hz] (rightmost point: the controller's 5 kHz)"},
}


def sweep_table(d, name):
    """Per design and swept value: the decrease against the passive car on the same road (eq 43), mean and 95 % CI
    (Student t) over the roads; a failed run counts as missing."""
    from scipy import stats
    sw = SWEEPS[name]
    passive = {int(r["case"]): r for r in rows(d, sw["passive"] + ".csv")}
    out = []
    for design in sw["designs"]:
        by, ok = {}, {}
        for r in rows(d, design + ".csv"):
            p = passive[int(r["case"])]
            n = float(r[sw["column"]])
            by.setdefault(n, [])
            ok.setdefault(n, True)
            if r["status"] != "ok" or p["status"] != "ok":
                ok[n] = False
                continue
            by[n].append(100.0 * (1.0 - float(r["rms_body_acc_m_s2"]) / float(p["rms_body_acc_m_s2"])))
            ok[n] = ok[n] and r["constraints_ok"] == "true"
        for n in sorted(by):
            v = by[n]
            mean = sum(v) / len(v) if v else float("nan")
            ci = (stats.t.ppf(0.975, len(v) - 1) * math.sqrt(sum((x - mean) ** 2 for x in v) / (len(v) - 1) / len(v))
                  if len(v) > 1 else float("nan"))
            out.append({"design": design, sw["key"]: n, "roads": len(v), "decrease_pct": mean, "decrease_pct_ci95": ci,
                        "constraints_ok": str(ok[n]).lower()})
    return out


def sweep(d, name):
    sw = SWEEPS[name]
    out = sweep_table(d, name)
    fig, ax = _figure(7.5, 3.8)
    for i, design in enumerate(sw["designs"]):
        sel = [r for r in out if r["design"] == design]
        x = [r[sw["key"]] if r[sw["key"]] != 0 else sw["zero_at"] for r in sel]  # 0 drawn at its edge
        ax.errorbar(x, [r["decrease_pct"] for r in sel], yerr=[r["decrease_pct_ci95"] for r in sel], capsize=3,
                    label=design, **_line(i + 1))
    if sw["log"]:
        ax.set_xscale("log")
    ax.set_yscale("symlog", linthresh=100)
    ax.axhline(0, color="k", lw=0.8)
    ax.set_xlabel(sw["xlabel"])
    ax.set_ylabel("RMS body acceleration decrease vs passive [%]")
    ax.set_title("Class B, 40 km/h, realistic sensors: 5 roads per point, 95 % CI")
    ax.legend()
    return fig


def _write_rows(table, out):
    """Rows of dicts as a CSV file (NaN as empty), renamed into place when complete."""
    with open(table + ".tmp", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(out[0]))
        w.writeheader()
        for r in out:
            w.writerow({k: ("" if isinstance(v, float) and math.isnan(v) else v) for k, v in r.items()})
    os.replace(table + ".tmp", table)


def write_sweep_table(d, name):
    _write_rows(os.path.join(d, name + ".csv"), sweep_table(d, name))


# -- road preview (studies/preview.yaml) --------------------------------------

PREVIEW = {
    "horizon": {"stages": [("lqr_h0", 0.0), ("lqr_h005", 0.05), ("lqr_h01", 0.1), ("lqr_h02", 0.2), ("lqr_h03", 0.3),
                           ("lqr_h05", 0.5)],
                "key": "horizon_s", "xlabel": "preview horizon [s]"},
    "noise": {"stages": [("lqr_n0", 0.0), ("lqr_n001", 0.001), ("lqr_h02", 0.003), ("lqr_n005", 0.005), ("lqr_n01", 0.01)],
              "key": "noise_m", "xlabel": "previewed height's noise, standard deviation [m] (0.2 s horizon)"},
}
PREVIEW_BOUNDS = [("front_sc_h2", 0.0), ("front_sc_h2p005", 0.05), ("front_sc_h2p01", 0.1), ("front_sc_h2p02", 0.2),
                  ("front_sc_h2p03", 0.3), ("front_sc_h2p05", 0.5)]
PREVIEW_FRONTS = [("front_sc_lqr", 0.0), ("front_sc_lqrp02", 0.2)]


def preview_table(d):
    """The preview study's figures as rows: per sweep and value, the preview LQ's decrease against the passive car on
    the same road (mean and 95 % CI over the roads, constraints met on every road?), and per horizon the bound (the
    exact preview LQ's best point no worse than passive in 3-sigma S_c) and the design's own front's."""
    from scipy import stats
    out = []
    for sweep, sw in PREVIEW.items():
        for stage, x in sw["stages"]:
            r = rows(d, stage + ".csv")
            v = [float(c["rms_body_acc_decrease_pct"]) for c in r if c["status"] == "ok" and c["rms_body_acc_decrease_pct"]]
            mean = sum(v) / len(v) if v else float("nan")
            ci = (stats.t.ppf(0.975, len(v) - 1) * math.sqrt(sum((y - mean) ** 2 for y in v) / (len(v) - 1) / len(v))
                  if len(v) > 1 else float("nan"))
            out.append({"sweep": sweep, "value": x, "series": "lqr, default weights (S_c free up to 1)", "roads": len(v), "decrease_pct": mean,
                        "decrease_pct_ci95": ci, "constraints_ok": str(all(c["constraints_ok"] == "true" for c in r)).lower()})
    for series, table in (("H2 preview bound, ideal force (3-sigma S_c <= passive's)", PREVIEW_BOUNDS),
                          ("lqr's front, hydraulic (3-sigma S_c <= passive's)", PREVIEW_FRONTS)):
        for stage, x in table:
            s = rows(d, stage + "_summary.csv")[0]
            out.append({"sweep": "horizon", "value": x, "series": series, "roads": "", "decrease_pct": num(s["decrease_no_worse_than_passive_pct"]),
                        "decrease_pct_ci95": float("nan"), "constraints_ok": ""})
    return out


def preview(d):
    out = preview_table(d)
    fig, axes = _figure(10.0, 3.8, 1, 2)
    for ax, (sweep, sw) in zip(axes, PREVIEW.items()):
        series = list(dict.fromkeys(r["series"] for r in out if r["sweep"] == sweep))
        for i, s in enumerate(series):
            sel = sorted([r for r in out if r["sweep"] == sweep and r["series"] == s], key=lambda r: r["value"])
            st = {"color": "k", "marker": "D", "linestyle": "-"} if s.startswith("H2") else _line(i + 1)
            ax.errorbar([r["value"] for r in sel], [r["decrease_pct"] for r in sel],
                        yerr=[0 if math.isnan(r["decrease_pct_ci95"]) else r["decrease_pct_ci95"] for r in sel],
                        capsize=3, label=s, **st)
        ax.set_xlabel(sw["xlabel"])
        ax.set_ylabel("RMS body acceleration decrease vs passive [%]")
        ax.axhline(0, color="k", lw=0.8)
        ax.legend(fontsize=7)
    axes[0].set_title("Class C, 40 km/h: preview horizon")
    axes[1].set_title("Class C, 40 km/h: preview noise")
    return fig


def write_preview_table(d):
    _write_rows(os.path.join(d, "preview.csv"), preview_table(d))


# -- the catalogue -----------------------------------------------------------

PAPER = [  # name, caption, the tables it reads, the function
    ("table2", "Table 2: the tuned HOSM-NSTSM gains beside the paper's", ["table2.csv"], table2),
    ("table4", "Table 4: RMS body acceleration per design and road class", ["table4.csv"], table4),
    ("table5", "Table 5: RAISC under parameter uncertainty and sensor noise", ["table5.csv"], table5),
    ("fig6a", "Fig 6a: the insensitive index of every packet band", ["fig6a_insensitive_index.csv"], fig6a),
    ("fig6b", "Fig 6b: one-vs-rest ROC of the road classifier", ["fig6b_roc.csv"], roc),
    ("fig7_8", "Figs 7-8: RAISC on the A-B-C validation run", ["fig7_8_traces.csv"], fig7_8),
    ("fig9a", "Fig 9a: the classification interval", ["fig9a_interval.csv"], fig9a),
    ("fig9b", "Fig 9b: the feature cases", ["fig9b_features.csv"], fig9b),
    ("fig10", "Fig 10: PSD of the body acceleration", ["fig10_psd.csv"], fig10),
]


def catalogue(d):
    """The figures of study directory d: (name, caption, tables read, draw()) for those whose tables are there."""
    out = []
    for name, caption, needs, fn in PAPER:
        if all(os.path.exists(os.path.join(d, n)) for n in needs):
            out.append((name, caption, needs, lambda fn=fn: fn(d)))
    for pair, fronts in sorted(_front_groups(d).items()):
        needs = [os.path.basename(p) for _, p in fronts] + [os.path.basename(p).replace(".csv", "_summary.csv") for _, p in fronts]
        out.append((f"pareto_{pair}", f"Pareto fronts, {pair}: every design, the H2 reference and the passive car", needs,
                    lambda pair=pair: pareto(d, pair)))
    for t in robustness_tables(d):
        out.append((os.path.splitext(t)[0], f"Classifier robustness ({t}): % of frames right per cell", [t],
                    lambda t=t: robustness(d, t)))
    needs = ([s + ".csv" for sw in PREVIEW.values() for s, _ in sw["stages"]] +
             [s + "_summary.csv" for s, _ in PREVIEW_BOUNDS + PREVIEW_FRONTS])
    if all(os.path.exists(os.path.join(d, n)) for n in needs):
        out.append(("preview", "Road preview: decrease against the horizon and the noise, beside the limit", sorted(set(needs)),
                    lambda: preview(d)))
    for name, sw in SWEEPS.items():
        needs = [sw["passive"] + ".csv"] + [x + ".csv" for x in sw["designs"]]
        if all(os.path.exists(os.path.join(d, n)) for n in needs):
            out.append((name, f"Sensor sweep: {sw['xlabel']}", needs, lambda name=name: sweep(d, name)))
    return out


def study_profile(d):
    """The study profile that wrote d ("" for the full study), from any sidecar that says."""
    import json
    for p in sorted(glob.glob(os.path.join(d, "*.csv.json"))):
        try:
            with open(p) as f:
                return json.load(f).get("profile", "") or ""
        except (OSError, ValueError):
            continue
    return ""


def write_pngs(d, out_dir=None, names=None, dpi=120):
    """Every figure of d (or those named) as NAME.png in out_dir (default d/figures); returns the paths."""
    out_dir = out_dir or os.path.join(d, "figures")
    os.makedirs(out_dir, exist_ok=True)
    written = []
    profile = study_profile(d)
    for name, _, _, draw in catalogue(d):
        if names is not None and name not in names:
            continue
        fig = draw()
        if profile:  # a quick profile's figures are not the full study's
            fig.text(0.99, 0.005, f"profile {profile}: not the full study", ha="right", va="bottom", fontsize=8,
                     color=COLOURS[5])
        path = os.path.join(out_dir, name + ".png")
        fig.savefig(path + ".tmp.png", dpi=dpi)
        os.replace(path + ".tmp.png", path)
        plt.close(fig)
        written.append(path)
    return written
