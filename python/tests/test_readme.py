"""The README's figures are the result files' (Table 4, the classifier's scores), checked on every run."""
import re

import raisc

LABELS = {"raisc, iso_psd classifier": "raisc_iso_psd"}


def test_table4_in_the_readme_is_results_paper_table4(source):
    readme = (source / "README.md").read_text()
    t = raisc.read_table(source / "results" / "paper" / "table4.csv", pandas=False)
    rows = {(c, r): i for i, (c, r) in enumerate(zip(t["controller"], t["road"]))}
    block = readme[readme.index("## Table 4, ours beside the paper's"):]
    block = block[:block.index("\n\n", block.index("| design |"))]
    checked = 0
    for line in block.splitlines():
        if not line.startswith("|"):
            continue
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) != 5 or cells[0] in ("design", "---"):
            continue
        design = LABELS.get(cells[0], cells[0])
        for road, cell in zip(["A", "B", "C", "All"], cells[1:]):
            i = rows[(design, road)]
            m = re.match(r"([\d.]+) ± ([\d.]+)(?: \((-?\d+) %\))?", cell)
            assert m, cell
            assert m.group(1) == f"{t['rms_body_acc_m_s2'][i]:.3f}", (design, road, cell)
            assert m.group(2) == f"{t['rms_body_acc_m_s2_ci95'][i]:.3f}", (design, road, cell)
            if m.group(3) is not None:
                assert int(m.group(3)) == round(t["decrease_pct"][i]), (design, road, cell)
            paper = re.search(r"paper ([\d.]+)", cell)
            if paper:
                assert paper.group(1) == f"{t['paper_rms_body_acc_m_s2'][i]:.3f}", (design, road, cell)
            assert ("✗" in cell) == (t["constraints_ok"][i] == "false"), (design, road, cell)
            checked += 1
    assert checked == len(t["controller"])


def test_the_classifier_scores_in_the_readme_are_classifier_csv(source):
    readme = " ".join((source / "README.md").read_text().split())
    t = raisc.read_table(source / "results" / "paper" / "classifier.csv", pandas=False)
    f = {(d, m): v for d, m, v in zip(t["dataset"], t["method"], t["f_score"])}
    m = re.search(r"testing F-score ([\d.]+) with the paper's PNN, ([\d.]+) with the model-based iso_psd \(paper ([\d.]+)\); "
                  r"RAISC's online validation ([\d.]+) / ([\d.]+) \(paper ([\d.]+)\)", readme)
    assert m, "the README's classifier sentence"
    assert m.group(1) == f"{f[('testing', 'pnn')]:.3f}" and m.group(2) == f"{f[('testing', 'iso_psd')]:.3f}"
    assert m.group(4) == f"{f[('validation_online_raisc', 'pnn')]:.3f}"
    assert m.group(5) == f"{f[('validation_online_raisc', 'iso_psd')]:.3f}"
