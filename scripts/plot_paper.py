#!/usr/bin/python3
"""Render the paper study's tables (results/paper/*.csv) as figures like the
paper's: PNG files in DIR/figures/. Usage: scripts/plot_paper.py [DIR]"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def rows(d, name):
    with open(os.path.join(d, name)) as f:
        return list(csv.DictReader(f))


def num(x):
    try:
        return float(x)
    except (TypeError, ValueError):
        return float("nan")


def profile(d):
    """The study profile that wrote d ("" for the full study), from a sidecar."""
    try:
        with open(os.path.join(d, "table4.csv.json")) as f:
            return json.load(f).get("profile", "")
    except (OSError, ValueError):
        return ""


def save(fig, d, name):
    os.makedirs(os.path.join(d, "figures"), exist_ok=True)
    p = profile(d)
    if p:  # a quick profile's figures are not the paper study's
        fig.text(0.99, 0.01, f"profile {p}: not the full study", ha="right", va="bottom", fontsize=9, color="r")
    fig.tight_layout()
    fig.savefig(os.path.join(d, "figures", name), dpi=120)
    plt.close(fig)


def table4(d):
    r = rows(d, "table4.csv")
    ctrls = ["passive", "ann", "ihosm", "raisc", "skyhook", "lqr", "raisc_iso_psd"]
    roads = ["A", "B", "C", "All"]
    fig, ax = plt.subplots(figsize=(9, 4))
    w = 0.8 / len(ctrls)
    for i, c in enumerate(ctrls):
        vals = [num(next(x for x in r if x["controller"] == c and x["road"] == rd)["rms_body_acc_m_s2"]) for rd in roads]
        err = [num(next(x for x in r if x["controller"] == c and x["road"] == rd)["rms_body_acc_m_s2_ci95"]) for rd in roads]
        ax.bar([k + i * w for k in range(4)], vals, w, yerr=err, label=c, capsize=2)
        paper = [num(next(x for x in r if x["controller"] == c and x["road"] == rd)["paper_rms_body_acc_m_s2"]) for rd in roads]
        ax.plot([k + i * w for k in range(4)], paper, "k_", markersize=12)
    ax.set_xticks([k + 0.4 - w / 2 for k in range(4)], roads)
    ax.set_ylabel("RMS body acceleration [m/s$^2$]")
    ax.set_title("Table 4: ours (bars, 95 % CI) and the paper's (black dashes)")
    ax.legend(ncol=3, fontsize=8)
    save(fig, d, "table4.png")


def table5(d):
    r = rows(d, "table5.csv")
    labels = sorted({(x["parameter"], x["uncertainty"]) for x in r}, key=lambda t: [x for x in r].index(
        next(y for y in r if (y["parameter"], y["uncertainty"]) == t)))
    fig, ax = plt.subplots(figsize=(12, 5))
    for i, road in enumerate("ABC"):
        sel = [next(x for x in r if (x["parameter"], x["uncertainty"]) == l and x["road"] == road) for l in labels]
        ours = [num(x["decrease_pct"]) for x in sel]
        err = [num(x["decrease_pct_ci95"]) for x in sel]
        paper = [num(x["paper_decrease_pct"]) for x in sel]
        ax.bar([k + i * 0.27 for k in range(len(labels))], ours, 0.27, yerr=err, capsize=1.5, label=f"ours {road}")
        ax.plot([k + i * 0.27 for k in range(len(labels))], paper, "k_", markersize=8)
    # The noise rows reach -3000 %: a symmetric log axis keeps the +-50 % rows readable.
    ax.set_yscale("symlog", linthresh=50, linscale=3)
    ax.axhline(0, color="k", lw=0.5)
    ax.set_xticks([k + 0.27 for k in range(len(labels))], [f"{p}\n{u}" for p, u in labels], fontsize=6, rotation=90)
    ax.set_ylabel("% decrease of RMS body acceleration\n(symlog, linear within +-50 %)")
    ax.set_title("Table 5: RAISC under uncertainty and sensor noise (black: paper)")
    ax.legend(fontsize=8)
    save(fig, d, "table5.png")


def table2(d):
    r = rows(d, "table2.csv")
    fig, axes = plt.subplots(1, 4, figsize=(10, 3))
    for ax, p in zip(axes, ["kappa1", "kappa2", "beta1", "beta2"]):
        sel = [x for x in r if x["parameter"] == p]
        ax.bar([k - 0.2 for k in range(len(sel))], [num(x["ours"]) for x in sel], 0.4, label="ours")
        ax.bar([k + 0.2 for k in range(len(sel))], [num(x["paper"]) for x in sel], 0.4, label="paper")
        ax.set_xticks(range(len(sel)), [x["road"] for x in sel])
        ax.set_title(p)
    axes[0].legend(fontsize=8)
    save(fig, d, "table2.png")


def fig6(d):
    r = [x for x in rows(d, "fig6a_insensitive_index.csv")]
    fig, ax = plt.subplots(figsize=(9, 3.5))
    for sig, mk in [("wheel_acc", "o-"), ("body_acc", "s--")]:
        for road in "ABC":
            sel = [x for x in r if x["signal"] == sig and x["road"] == road and num(x["theta"]) >= 0]
            ax.semilogy([(num(x["f_lo_hz"]) + num(x["f_hi_hz"])) / 2 for x in sel], [max(num(x["theta"]), 1e-6) for x in sel],
                        mk, markersize=3, label=f"{sig} {road}")
    ax.set_xlabel("band centre [Hz]")
    ax.set_ylabel("insensitive index theta")
    ax.set_title("Fig 6a: insensitive index per wavelet-packet band")
    ax.legend(fontsize=7, ncol=2)
    save(fig, d, "fig6a.png")
    roc = rows(d, "fig6b_roc.csv")
    fig, ax = plt.subplots(figsize=(4, 4))
    for c in "ABC":
        sel = sorted([x for x in roc if x["class"] == c], key=lambda x: (num(x["fpr"]), num(x["tpr"])))
        fpr = [0.0] + [num(x["fpr"]) for x in sel] + [1.0]
        tpr = [0.0] + [num(x["tpr"]) for x in sel] + [1.0]
        auc = sum((fpr[k + 1] - fpr[k]) * (tpr[k + 1] + tpr[k]) / 2 for k in range(len(fpr) - 1))  # trapezoids
        ax.plot(fpr[1:-1], tpr[1:-1], "o-", markersize=3, label=f"{c} (AUC {auc:.3f})")
    ax.plot([0, 1], [0, 1], "k:")
    ax.set_xlabel("false positive rate")
    ax.set_ylabel("true positive rate")
    ax.set_title("Fig 6b: one-vs-rest ROC (testing)")
    ax.legend()
    save(fig, d, "fig6b.png")


def fig9(d):
    a = rows(d, "fig9a_interval.csv")
    fig, ax = plt.subplots(figsize=(4.5, 3.5))
    ax.plot([num(x["lambda_s"]) for x in a], [num(x["f_score_testing"]) for x in a], "o-", label="testing")
    ax.plot([num(x["lambda_s"]) for x in a], [num(x["f_score_validation"]) for x in a], "s--", label="validation")
    ax.plot([1.0], [num(next(x for x in a if x["lambda_s"] == "1")["paper_f_score"])], "k*", markersize=10, label="paper")
    ax.set_xlabel("classification interval lambda [s]")
    ax.set_ylabel("F-score")
    ax.set_title("Fig 9a")
    ax.legend()
    save(fig, d, "fig9a.png")
    b = rows(d, "fig9b_features.csv")
    fig, ax = plt.subplots(figsize=(5, 3.5))
    for i, cs in enumerate(["Cs-1", "Cs-2", "Cs-3"]):
        sel = [x for x in b if x["feature_case"] == cs]
        ax.bar([k + i * 0.27 for k in range(len(sel))], [num(x["f1"]) for x in sel], 0.27, label=cs)
    ax.set_xticks([k + 0.27 for k in range(3)], ["A", "B", "C"])
    ax.set_xlabel("road class")
    ax.set_ylabel("F1 (testing)")
    ax.set_title("Fig 9b: feature cases")
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0))  # off the bars
    save(fig, d, "fig9b.png")


def fig10(d):
    r = rows(d, "fig10_psd.csv")
    fig, axes = plt.subplots(1, 3, figsize=(12, 3.5))
    for ax, road in zip(axes, "ABC"):
        for c in ["passive", "ann", "ihosm", "raisc", "skyhook", "lqr"]:
            sel = [x for x in r if x["controller"] == c and x["road"] == road]
            ax.loglog([num(x["frequency_hz"]) for x in sel], [num(x["psd_m2_s4_per_hz"]) for x in sel], label=c, lw=1)
        ax.set_title(f"Fig 10: class {road}")
        ax.set_xlabel("frequency [Hz]")
    axes[0].set_ylabel("PSD of body acceleration [(m/s$^2$)$^2$/Hz]")
    axes[0].legend(fontsize=7)
    save(fig, d, "fig10.png")


def fig7_8(d):
    r = rows(d, "fig7_8_traces.csv")
    t = [num(x["t_s"]) for x in r]
    fig, axes = plt.subplots(5, 1, figsize=(9, 9), sharex=True)
    axes[0].plot(t, [ord(x["true_class"]) - 65 for x in r], label="true")
    axes[0].plot(t, [ord(x["estimated_class"]) - 65 for x in r], "--", label="estimated")
    axes[0].set_yticks([0, 1, 2], ["A", "B", "C"])
    axes[0].legend(fontsize=8)
    axes[0].set_title("Figs 7-8: RAISC on the A-B-C validation run")
    for ax, key, lab in zip(axes[1:], ["body_acc_m_s2", "stroke_m", "force_N", "tire_load_ratio"],
                            ["body acc [m/s$^2$]", "stroke [m]", "F_a [N]", "S_c [-]"]):
        ax.plot(t, [num(x[key]) for x in r], lw=0.6)
        ax.set_ylabel(lab)
    axes[2].axhline(0.08, color="r", lw=0.5)
    axes[2].axhline(-0.08, color="r", lw=0.5)
    axes[3].axhline(1500, color="r", lw=0.5)
    axes[3].axhline(-1500, color="r", lw=0.5)
    axes[4].axhline(1.0, color="r", lw=0.5)
    axes[4].set_xlabel("t [s]")
    save(fig, d, "fig7_8.png")


def main():
    d = sys.argv[1] if len(sys.argv) > 1 else "results/paper"
    for f in (table2, table4, table5, fig6, fig9, fig10, fig7_8):
        f(d)
    print(f"plot_paper: figures in {os.path.join(d, 'figures')}")


if __name__ == "__main__":
    main()
