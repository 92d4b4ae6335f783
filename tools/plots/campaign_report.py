#!/usr/bin/env python3
"""The report of a campaign folder (evtol_campaign; campaign/results_files.h says what the
folder holds): DIR/report.html with its PNGs in DIR/plots/, to open in a browser.

  campaign_report.py DIR

The page: how many runs passed, failed and are missing; per criterion its limit, the
spread of the metric and how many runs missed it, with a histogram of the metric and the
limit drawn on it; the dispersed values' histograms (failed runs in red); the time
histories of the worst runs (least margin to any limit; a run that failed to fly first);
the failed runs with their reasons; the campaign file. Drawn from the folder's files alone
and without dates, so a merged folder's report is the same as the whole campaign's.
Needs matplotlib (Debian's python3-matplotlib)."""
import csv
import html
import math
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

WORST = 5  # runs whose time histories are drawn
PNG = {"dpi": 90, "metadata": {"Software": None}}  # no version in the file: the same bytes each time


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def number(s):
    try:
        v = float(s)
    except (TypeError, ValueError):
        return None
    return v if math.isfinite(v) else None


def fmt(v):
    return "" if v is None else "%.4g" % v


def margin(run, criteria):
    """The least margin to any limit, relative to the limit (1 where it is 0); -inf for a
    run that failed to fly or missed a metric."""
    if run["error"]:
        return -math.inf
    m = math.inf
    for c in criteria:
        v = number(run[c["metric"]])
        if v is None:
            return -math.inf
        for side, sign in (("max", 1.0), ("min", -1.0)):
            lim = number(c[side])
            if lim is not None:
                m = min(m, sign * (lim - v) / (abs(lim) if lim != 0 else 1.0))
    return m


def criterion_plot(path, c, runs):
    vals = [number(r[c["metric"]]) for r in runs]
    ok = [v for v, r in zip(vals, runs) if v is not None and r["pass"] == "1"]
    bad = [v for v, r in zip(vals, runs) if v is not None and r["pass"] != "1"]
    fig, ax = plt.subplots(figsize=(5.2, 3.2))
    both = ok + bad
    bins = 20 if len(both) > 40 else max(5, len(both) // 2)
    lo, hi = (min(both), max(both)) if both else (0.0, 1.0)
    for side in ("min", "max"):
        lim = number(c[side])
        if lim is not None:
            lo, hi = min(lo, lim), max(hi, lim)
    if hi <= lo:
        hi = lo + 1.0
    edges = [lo + (hi - lo) * i / bins for i in range(bins + 1)]
    ax.hist([ok, bad], bins=edges, stacked=True, color=["#1f6feb", "#d1242f"], label=["passed", "failed"])
    for side in ("min", "max"):
        lim = number(c[side])
        if lim is not None:
            ax.axvline(lim, color="k", linestyle="--", linewidth=1.2)
            ax.annotate("%s %s" % (side, fmt(lim)), (lim, 1), xycoords=("data", "axes fraction"),
                        xytext=(3, -12), textcoords="offset points", fontsize=8)
    ax.set_xlabel(c["metric"])
    ax.set_ylabel("runs")
    ax.legend(fontsize=8, loc="upper left")
    fig.tight_layout()
    fig.savefig(path, **PNG)
    plt.close(fig)


def dispersion_plot(path, dispersions, runs):
    numeric = [d for d in dispersions if any(number(r[d["column"]]) is not None for r in runs)]
    if not numeric:
        return False
    cols = 3
    rows = (len(numeric) + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 2.6 * rows), squeeze=False)
    for k, d in enumerate(numeric):
        ax = axes[k // cols][k % cols]
        ok = [number(r[d["column"]]) for r in runs if r["pass"] == "1" and number(r[d["column"]]) is not None]
        bad = [number(r[d["column"]]) for r in runs if r["pass"] != "1" and number(r[d["column"]]) is not None]
        both = ok + bad
        lo, hi = min(both), max(both)
        if hi <= lo:
            hi = lo + 1.0
        bins = 15 if len(both) > 40 else max(5, len(both) // 2)
        edges = [lo + (hi - lo) * i / bins for i in range(bins + 1)]
        ax.hist([ok, bad], bins=edges, stacked=True, color=["#1f6feb", "#d1242f"])
        ax.set_title(d["column"], fontsize=8)
        ax.tick_params(labelsize=7)
    for k in range(len(numeric), rows * cols):
        axes[k // cols][k % cols].axis("off")
    fig.tight_layout()
    fig.savefig(path, **PNG)
    plt.close(fig)
    return True


PANELS = [("height_m", "height, m"), ("airspeed_mps", "airspeed, m/s"), ("climb_mps", "climb rate, m/s"),
          ("pitch_rate_deg_s", "pitch rate, deg/s"), ("roll_deg", "roll, deg"), ("pitch_deg", "pitch, deg"),
          ("tilt_deg", "nacelle tilt, deg"), ("state_of_charge", "state of charge")]


def worst_plot(path, folder, worst):
    fig, axes = plt.subplots(len(PANELS) // 2, 2, figsize=(11, 2.3 * len(PANELS) // 2), sharex=True, squeeze=False)
    drawn = 0
    for r in worst:
        trace = os.path.join(folder, "traces", "run_%06d.csv" % int(r["run"]))
        if not os.path.exists(trace):
            continue
        rows = read_rows(trace)
        if not rows:
            continue
        t = [float(x["t_s"]) for x in rows]
        for k, (col, label) in enumerate(PANELS):
            ax = axes[k // 2][k % 2]
            ax.plot(t, [number(x[col]) if number(x[col]) is not None else math.nan for x in rows], linewidth=1,
                    label="run %s" % r["run"])
            ax.set_ylabel(label, fontsize=8)
            ax.tick_params(labelsize=7)
        drawn += 1
    if drawn == 0:
        plt.close(fig)
        return False
    for ax in axes[-1]:
        ax.set_xlabel("sim time, s", fontsize=8)
    axes[0][0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, **PNG)
    plt.close(fig)
    return True


def table(header, rows):
    out = ["<table><tr>" + "".join("<th>%s</th>" % html.escape(h) for h in header) + "</tr>"]
    for r in rows:
        out.append("<tr>" + "".join("<td>%s</td>" % html.escape(str(c)) for c in r) + "</tr>")
    return "\n".join(out) + "</table>"


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    folder = sys.argv[1]
    info = {r["key"]: r["value"] for r in read_rows(os.path.join(folder, "info.csv"))}
    criteria = read_rows(os.path.join(folder, "criteria.csv"))
    dispersions = read_rows(os.path.join(folder, "dispersions.csv"))
    runs = sorted(read_rows(os.path.join(folder, "runs.csv")), key=lambda r: int(r["run"]))
    with open(os.path.join(folder, "campaign.yaml")) as f:
        campaign_text = f.read()
    total = int(info["runs"])
    present = {int(r["run"]) for r in runs}
    missing = [i for i in range(total) if i not in present]
    passed = sum(1 for r in runs if r["pass"] == "1")
    os.makedirs(os.path.join(folder, "plots"), exist_ok=True)

    parts = ["<!DOCTYPE html>\n<html><head><meta charset='utf-8'><title>campaign %s</title>" % html.escape(info["name"]),
             "<style>body{font-family:sans-serif;margin:1.5em;max-width:1200px}table{border-collapse:collapse;"
             "margin:0.5em 0}td,th{border:1px solid #bbb;padding:2px 8px;font-size:90%;text-align:left}"
             "th{background:#eee}.fail{color:#d1242f}img{max-width:100%;margin:4px}pre{background:#f6f8fa;"
             "padding:8px;font-size:85%}</style></head><body>",
             "<h1>Campaign %s</h1>" % html.escape(info["name"]),
             "<p>%d of %d runs in this folder: <b>%d passed</b>, <b class='fail'>%d failed</b>%s. Campaign seed %s. "
             "Rows: <a href='runs.csv'>runs.csv</a>.</p>" %
             (len(runs), total, passed, len(runs) - passed,
              (", %d missing (%s)" % (len(missing), compact(missing))) if missing else "", html.escape(info["seed"]))]

    parts.append("<h2>Criteria</h2>")
    crit_rows = []
    for c in criteria:
        vals = [(number(r[c["metric"]]), r) for r in runs]
        measured = sorted(v for v, _ in vals if v is not None)
        missed = 0
        for v, r in vals:
            lo, hi = number(c["min"]), number(c["max"])
            if v is None or (lo is not None and v < lo) or (hi is not None and v > hi):
                missed += 1
        limit = " and ".join(x for x in (("min " + c["min"]) if c["min"] else "", ("max " + c["max"]) if c["max"] else "") if x)
        crit_rows.append([c["metric"], limit, fmt(measured[0]) if measured else "",
                          fmt(measured[len(measured) // 2]) if measured else "", fmt(measured[-1]) if measured else "",
                          len(runs) - len(measured), missed])
    parts.append(table(["metric", "limit", "min", "median", "max", "not measured", "runs missing it"], crit_rows))
    for c in criteria:
        name = "criterion_%s.png" % c["metric"]
        criterion_plot(os.path.join(folder, "plots", name), c, runs)
        parts.append("<img src='plots/%s' alt='%s'>" % (name, html.escape(c["metric"])))

    parts.append("<h2>Worst runs</h2>")
    ranked = sorted(runs, key=lambda r: (margin(r, criteria), int(r["run"])))
    worst = ranked[:WORST]
    parts.append("<p>The %d runs with the least margin to a limit (relative to the limit; a run that failed to "
                 "fly first).</p>" % len(worst))
    parts.append(table(["run", "seed", "least margin", "passed", "failed criteria", "error"],
                       [[r["run"], r["seed"], fmt(margin(r, criteria)) if math.isfinite(margin(r, criteria)) else "-",
                         "yes" if r["pass"] == "1" else "no", r["failed_criteria"], r["error"]] for r in worst]))
    if worst_plot(os.path.join(folder, "plots", "worst_runs.png"), folder, worst):
        parts.append("<img src='plots/worst_runs.png' alt='time histories of the worst runs'>")

    parts.append("<h2>Dispersions</h2>")
    disp_rows = []
    for d in dispersions:
        vals = [number(r[d["column"]]) for r in runs]
        vals = [v for v in vals if v is not None]
        disp_rows.append([d["column"], d["distribution"], fmt(min(vals)) if vals else "", fmt(max(vals)) if vals else ""])
    parts.append(table(["value", "distribution", "lowest drawn", "highest drawn"], disp_rows))
    if dispersion_plot(os.path.join(folder, "plots", "dispersions.png"), dispersions, runs):
        parts.append("<p>Each dispersed value over the runs (red: failed runs).</p>"
                     "<img src='plots/dispersions.png' alt='dispersed values'>")

    failed = [r for r in runs if r["pass"] != "1"]
    parts.append("<h2>Failed runs (%d)</h2>" % len(failed))
    if failed:
        parts.append(table(["run", "seed", "failed criteria", "error"],
                           [[r["run"], r["seed"], r["failed_criteria"], r["error"]] for r in failed]))
    parts.append("<p>Fly one again: <code>evtol_campaign run CAMPAIGN.yaml --runs N</code> (its values depend on the "
                 "campaign's seed and N alone).</p>")
    parts.append("<h2>Campaign file</h2><pre>%s</pre></body></html>\n" % html.escape(campaign_text))
    with open(os.path.join(folder, "report.html"), "w") as f:
        f.write("\n".join(parts))


def compact(indices):
    out, start = [], None
    for k, i in enumerate(indices):
        if start is None:
            start = i
        if k + 1 == len(indices) or indices[k + 1] != i + 1:
            out.append(str(start) if start == i else "%d-%d" % (start, i))
            start = None
    return ", ".join(out)


if __name__ == "__main__":
    main()
