"""One self-contained HTML report of a study directory (docs/report.md).

    raisc report DIR [--out FILE]                 # the CLI runs this module
    /usr/bin/python3 -m raisc.report DIR [--out FILE]
    raisc.report.write_report(DIR, out=None)      # from Python

Built from the directory's tables and their sidecars alone (a directory
copied from a cluster will do): the study's plan and timings, every figure
as inline SVG (raisc.figures), every table sortable and filterable with
units in its headers, broken constraints and failed runs marked, 95 % CIs
beside their values and the paper's numbers beside ours, each stage's
provenance folded. No network, no script or style from elsewhere; the CSVs
are linked relatively. A table or sidecar that cannot be read is shown as
such, with the reason; a directory with nothing to report is an error
(exit 2, nothing written).
"""
import argparse
import html
import io
import json
import os
import sys
import tempfile

from . import _raisc as _core
from ._tables import column_unit

MAX_ROWS = 300  # rows of a table written into the page; the CSV link has them all (the size goal: <= 5 MB)

CSS = """
body{font:14px/1.45 system-ui,sans-serif;margin:0 auto;max-width:1180px;padding:0 16px 40px;color:#111}
h1{font-size:22px;margin:18px 0 4px}h2{font-size:18px;border-bottom:1px solid #bbb;margin-top:28px}
nav a{margin-right:12px}code,pre{font:12px/1.35 ui-monospace,monospace}
pre{background:#f4f4f4;padding:8px;overflow:auto;max-height:360px}
table{border-collapse:collapse;font-size:12.5px;margin:6px 0}th,td{border:1px solid #ccc;padding:2px 6px;text-align:right}
th{background:#eee;cursor:pointer;position:sticky;top:0;white-space:nowrap}th.asc:after{content:" \\25B2"}
th.desc:after{content:" \\25BC"}td.t{text-align:left}tr.failed td{background:#fde2e2}tr.violation td{background:#fff1cc}
.mark{font-weight:bold;color:#a00}.paper{color:#555;font-style:italic}.unreadable{border-left:4px solid #a00;
padding:4px 10px;background:#fdf0f0}figure{margin:14px 0}figure svg{max-width:100%;height:auto}
figcaption{font-size:13px;color:#333}details{margin:4px 0}summary{cursor:pointer}.note{color:#555;font-size:12px}
input.filter{margin:4px 0;width:320px}.legend span{display:inline-block;padding:0 6px;margin-right:8px}
"""

SCRIPT = """
document.querySelectorAll('table.data').forEach(function (t) {
  t.querySelectorAll('th').forEach(function (th, col) {
    th.addEventListener('click', function () {
      var asc = !th.classList.contains('asc');
      t.querySelectorAll('th').forEach(function (h) { h.classList.remove('asc', 'desc'); });
      th.classList.add(asc ? 'asc' : 'desc');
      var body = t.tBodies[0], rows = Array.prototype.slice.call(body.rows);
      rows.sort(function (a, b) {
        var x = a.cells[col].dataset.v, y = b.cells[col].dataset.v;
        var nx = parseFloat(x), ny = parseFloat(y), c;
        if (!isNaN(nx) && !isNaN(ny)) c = nx - ny;
        else if (isNaN(nx) !== isNaN(ny)) c = isNaN(nx) ? 1 : -1;
        else c = String(x).localeCompare(String(y));
        return asc ? c : -c;
      });
      rows.forEach(function (r) { body.appendChild(r); });
    });
  });
});
document.querySelectorAll('input.filter').forEach(function (box) {
  box.addEventListener('input', function () {
    var q = box.value.toLowerCase(), t = document.getElementById(box.dataset.table);
    Array.prototype.forEach.call(t.tBodies[0].rows, function (r) {
      r.style.display = r.textContent.toLowerCase().indexOf(q) >= 0 ? '' : 'none';
    });
  });
});
"""


def esc(x):
    return html.escape(str(x), quote=True)


def _sidecar(path):
    """(the sidecar's JSON, None) or (None, why it cannot be read)."""
    p = path + ".json"
    if not os.path.exists(p):
        return None, None
    try:
        with open(p, encoding="utf-8") as f:
            return json.load(f), None
    except (OSError, ValueError) as e:
        return None, f"{os.path.basename(p)}: {e}"


def _read(path):
    """(header, rows of text as written, None) by raisc's own CSV rule, or (None, None, reason)."""
    try:
        header, rows = _core._read_text(path)
    except (_core.ConfigError, OSError) as e:
        return None, None, str(e)
    return header, rows, None


def _num(x):
    try:
        return float(x)
    except ValueError:
        return None


def _table_html(tid, name, header, rows, rel):
    """A sortable, filterable table: units in the headers, each X_ci95 beside X, paper_X after X, failed runs and
    broken constraints marked."""
    idx = {h: i for i, h in enumerate(header)}
    shown = []
    for h in header:
        if h.endswith("_ci95") and h[:-5] in idx:
            continue  # shown with its value
        if h.startswith("paper_") and h[6:] in idx:
            continue  # shown after ours
        shown.append(h)
        if "paper_" + h in idx:
            shown.append("paper_" + h)
    status = idx.get("status")
    ok = idx.get("constraints_ok")
    out = [f'<input class="filter" data-table="{tid}" placeholder="filter rows of {esc(name)}" aria-label="filter">',
           f'<table class="data" id="{tid}"><thead><tr>']
    for h in shown:
        unit = column_unit(h)
        label = h + (" ± 95 % CI" if h + "_ci95" in idx else "") + (f" [{unit}]" if unit else "")
        cls = ' class="paper"' if h.startswith("paper_") else ""
        out.append(f"<th{cls}>{esc(label)}</th>")
    out.append("</tr></thead><tbody>")
    failed = violated = 0
    for r in rows[:MAX_ROWS]:
        classes = []
        if status is not None and r[status] not in ("ok", ""):
            classes.append("failed")
            failed += 1
        elif ok is not None and r[ok] == "false":
            classes.append("violation")
            violated += 1
        out.append(f'<tr class="{" ".join(classes)}">' if classes else "<tr>")
        for h in shown:
            v = r[idx[h]]
            text = v
            if h + "_ci95" in idx and r[idx[h + "_ci95"]]:
                text = f"{v} ± {r[idx[h + '_ci95']]}"
            if h == "constraints_ok" and v == "false":
                text = '<span class="mark">✗ false</span>'
            else:
                text = esc(text)
            n = _num(v)
            td = "td" if n is not None or v == "" else 'td class="t"'
            cls = ' class="paper"' if h.startswith("paper_") else ""
            out.append(f'<{td}{cls} data-v="{esc(v)}">{text}</td>'.replace('<td class="t" class="paper"', '<td class="t paper"'))
        out.append("</tr>")
    out.append("</tbody></table>")
    note = []
    if len(rows) > MAX_ROWS:
        note.append(f"the first {MAX_ROWS} of {len(rows)} rows; all of them in <a href=\"{esc(rel)}\">{esc(name)}</a>")
    if failed:
        note.append(f'<span class="mark">{failed} failed run(s)</span> (red rows)')
    if violated:
        note.append(f'<span class="mark">{violated} run(s) broke a constraint</span> (yellow rows)')
    if note:
        out.append('<p class="note">' + "; ".join(note) + "</p>")
    return "".join(out), failed, violated


def _svg(fig):
    import matplotlib.pyplot as plt
    buf = io.StringIO()
    # No metadata: no date (the same tables give the same file) and no RDF block.
    fig.savefig(buf, format="svg", metadata={"Creator": None, "Date": None, "Format": None, "Type": None})
    plt.close(fig)
    text = buf.getvalue()
    return text[text.index("<svg"):]  # no XML prologue inside HTML


def _seconds(a, b):
    from datetime import datetime
    try:
        f = "%Y-%m-%dT%H:%M:%SZ"
        return (datetime.strptime(b, f) - datetime.strptime(a, f)).total_seconds()
    except (TypeError, ValueError):
        return None


def build(d, out):
    """The report's HTML text for study directory d, its links relative to the file `out`."""
    d = os.path.abspath(d)
    if not os.path.isdir(d):
        raise _core.ConfigError(f"{d}: not a directory")
    csvs = sorted(f for f in os.listdir(d) if f.endswith(".csv"))
    sidecars = {}
    for f in sorted(os.listdir(d)):
        if f.endswith(".json"):
            sidecars[f[:-5]] = _sidecar(os.path.join(d, f[:-5]))
    if not csvs or not sidecars:
        raise _core.ConfigError(f"{d}: no study here (no CSV table with a sidecar FILE.json: run 'raisc run STUDY --out {d}')")
    base = os.path.dirname(os.path.abspath(out))
    rel = lambda f: os.path.relpath(os.path.join(d, f), base)  # noqa: E731
    good = [s for s, why in sidecars.values() if s]
    study = next((s.get("study") for s in good if s.get("study")), os.path.basename(d))
    profile = next((s.get("profile") for s in good if "profile" in s), "")
    parts = [f"<!doctype html><html lang=\"en\"><head><meta charset=\"utf-8\"><title>raisc study {esc(study)}</title>"
             f"<style>{CSS}</style></head><body>",
             f"<h1>raisc study <code>{esc(study)}</code>{' (profile ' + esc(profile) + ')' if profile else ''}</h1>",
             f"<p class=\"note\">{esc(d)}: {len(csvs)} tables; raisc {esc(_core.__version__)} made this report from the "
             "tables and their sidecars alone. Red rows: failed runs; yellow rows: a broken constraint (✗); "
             "<i class=\"paper\">grey italics</i>: the paper's numbers.</p>",
             '<nav><a href="#plan">plan</a><a href="#figures">figures</a><a href="#tables">tables</a>'
             '<a href="#files">other files</a></nav>']

    # -- the plan: stages, kinds, cases, timings, provenance
    stages = {}
    for name, (s, why) in sidecars.items():
        if s and s.get("stage"):
            st = stages.setdefault(s["stage"], {"kind": s.get("kind", ""), "files": [], "sidecar": s, "start": None,
                                                "end": None, "cases": s.get("cases"), "failed": s.get("failed_cases")})
            st["files"].append(name)
            st["start"] = min(filter(None, [st["start"], s.get("start_utc")]), default=None)
            st["end"] = max(filter(None, [st["end"], s.get("end_utc")]), default=None)
            if s.get("files"):
                st["sidecar"] = s  # the stage's own table (its sidecar lists the stage's files)
    parts.append('<h2 id="plan">Plan and timings</h2>')
    study_file = next((s.get("study_file") for s in good if s.get("study_file")), None)
    plan_text, needs = None, {}
    for cand in filter(None, [study_file and os.path.join(d, study_file), study_file]):
        if os.path.exists(cand):
            try:
                plan_text = _core._study_plan(cand, profile or None)
                needs = _core._study_needs(cand, profile or None)
            except _core.ConfigError as e:
                plan_text = f"(the study file {cand} does not load: {e})"
            break
    if plan_text:
        parts.append(f"<details><summary>the study's plan (<code>raisc check {esc(study_file)}</code>)</summary>"
                     f"<pre>{esc(plan_text)}</pre></details>")
    else:
        parts.append(f'<p class="note">the study file {esc(study_file or "?")} is not here: the plan below is the sidecars\'.</p>')
    parts.append('<table class="data" id="plan-table"><thead><tr><th>stage</th><th>kind</th><th>needs</th><th>cases</th>'
                 '<th>failed</th><th>start (UTC)</th><th>wall [s]</th><th>threads</th><th>MPI ranks</th><th>files</th></tr></thead>'
                 '<tbody>')
    total = 0.0
    for name in sorted(stages, key=lambda n: (stages[n]["start"] or "", n)):
        st = stages[name]
        s = st["sidecar"]
        wall = _seconds(st["start"], st["end"])
        total += wall or 0.0
        files = " ".join(f'<a href="{esc(rel(f))}">{esc(f)}</a>' for f in sorted(st["files"]))
        cls = ' class="failed"' if st["failed"] else ""
        parts.append(f"<tr{cls}><td class=\"t\" data-v=\"{esc(name)}\">{esc(name)}</td><td class=\"t\" data-v=\"{esc(st['kind'])}\">"
                     f"{esc(st['kind'])}</td><td class=\"t\" data-v=\"{esc(' '.join(needs.get(name, [])))}\">"
                     f"{esc(', '.join(needs.get(name, [])) if name in needs else '?')}</td><td data-v=\"{esc(st['cases'])}\">{esc(st['cases'])}</td>"
                     f"<td data-v=\"{esc(st['failed'])}\">{esc(st['failed'])}</td><td class=\"t\" data-v=\"{esc(st['start'])}\">"
                     f"{esc(st['start'])}</td><td data-v=\"{'' if wall is None else wall}\">{'' if wall is None else int(wall)}</td>"
                     f"<td data-v=\"{esc(s.get('threads', ''))}\">{esc(s.get('threads', ''))}</td>"
                     f"<td data-v=\"{esc(s.get('mpi_ranks', ''))}\">{esc(s.get('mpi_ranks', ''))}</td><td class=\"t\" data-v=\"\">{files}</td></tr>")
    parts.append("</tbody></table>")
    parts.append(f'<p class="note">{len(stages)} stages, {int(total)} s of stage wall time (start to end of each).</p>')
    for name in sorted(stages):
        s = stages[name]["sidecar"]
        parts.append(f"<details><summary>provenance of stage {esc(name)} (commit {esc(s.get('git_commit', '?'))}, "
                     f"binary {esc(str(s.get('binary', '?'))[:12])}, seeds, resolved configuration)</summary>"
                     f"<pre>{esc(json.dumps(s, indent=1))}</pre></details>")
    bad_sidecars = [(n, why) for n, (s, why) in sidecars.items() if why]
    for n, why in bad_sidecars:
        parts.append(f'<div class="unreadable">sidecar of {esc(n)} unreadable: {esc(why)}</div>')

    # -- figures
    from . import figures
    parts.append('<h2 id="figures">Figures</h2>')
    cat = figures.catalogue(d)
    if not cat:
        parts.append('<p class="note">no figure: none of the tables the figures read is here.</p>')
    for name, caption, needs, draw in cat:
        links = ", ".join(f'<a href="{esc(rel(n))}">{esc(n)}</a>' for n in needs)
        try:
            svg = _svg(draw())
            parts.append(f'<figure id="fig-{esc(name)}" class="fig">{svg}<figcaption>{esc(caption)} (from {links})'
                         "</figcaption></figure>")
        except Exception as e:  # a table cut or damaged: the figure says so, the report goes on
            parts.append(f'<div class="unreadable" id="fig-{esc(name)}">figure {esc(name)} ({esc(caption)}) could not be '
                         f"drawn from {links}: {esc(type(e).__name__)}: {esc(e)}</div>")

    # -- tables
    parts.append('<h2 id="tables">Tables</h2>')
    main = {"table2.csv", "table4.csv", "table5.csv", "classifier.csv"}
    for k, f in enumerate(csvs):
        path = os.path.join(d, f)
        header, rows, why = _read(path)
        s, swhy = sidecars.get(f, (None, None))
        head = f'<a href="{esc(rel(f))}">{esc(f)}</a>'
        if why:
            parts.append(f'<details open id="table-{k}"><summary>{head}: <span class="mark">unreadable</span></summary>'
                         f'<div class="unreadable">{esc(why)}</div></details>')
            continue
        body, failed, violated = _table_html(f"t{k}", f, header, rows, rel(f))
        marks = (f' <span class="mark">{failed} failed</span>' if failed else "") + (
            f' <span class="mark">{violated} ✗</span>' if violated else "")
        stage = f", stage {esc(s['stage'])}" if s and s.get("stage") else ""
        prov = f'<div class="unreadable">sidecar unreadable: {esc(swhy)}</div>' if swhy else ""
        opened = " open" if f in main else ""
        parts.append(f'<details{opened} id="table-{k}"><summary>{head} ({len(rows)} rows{stage}){marks}</summary>{prov}'
                     f"{body}</details>")

    others = sorted(f for f in os.listdir(d) if not f.endswith((".csv", ".json")) and os.path.isfile(os.path.join(d, f))
                    and not f.startswith(".") and os.path.join(d, f) != os.path.abspath(out))
    parts.append('<h2 id="files">Other files</h2><p>' + " ".join(f'<a href="{esc(rel(f))}">{esc(f)}</a>' for f in others) + "</p>")
    parts.append(f"<script>{SCRIPT}</script></body></html>\n")
    return "".join(parts)


def write_report(d, out=None):
    """Writes the report of study directory d to `out` (default d/report.html), atomically; returns its path."""
    d = os.fspath(d)
    out = os.fspath(out) if out is not None else os.path.join(d, "report.html")
    text = build(d, out)
    folder = os.path.dirname(os.path.abspath(out))
    fd, tmp = tempfile.mkstemp(prefix=".report-", suffix=".tmp", dir=folder)
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            f.write(text)
        mask = os.umask(0)
        os.umask(mask)
        os.chmod(tmp, 0o666 & ~mask)  # as any file raisc writes (mkstemp's is 0600)
        os.replace(tmp, out)
    except BaseException:
        os.unlink(tmp)
        raise
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(prog="raisc report", description="One self-contained HTML report of a study directory.")
    ap.add_argument("dir", help="the study's output directory (raisc run STUDY --out DIR)")
    ap.add_argument("--out", help="the HTML file (default DIR/report.html)")
    a = ap.parse_args(argv)
    try:
        path = write_report(a.dir, a.out)
    except _core.ConfigError as e:
        print(f"raisc: error: {e}", file=sys.stderr)
        return 2
    except OSError as e:
        print(f"raisc: error: {e}", file=sys.stderr)
        return 1
    print(f"raisc report: {path} ({os.path.getsize(path) / 1e6:.2f} MB)", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
