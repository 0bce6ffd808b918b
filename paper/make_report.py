#!/usr/bin/env python3
"""The reproduction report (paper/README.md) from the figures' summaries.

`make paper` runs this. paper/report.toml says, figure by figure, which
summary.json files hold its numbers, the paper's claims with the value each
is judged by and the rule of the verdict, the tier and its convergence
statement; claims the analyses already judge (a summary's
"paper_statements") are taken as they are. paper/report.md.in is the text,
with {{...}} fields filled from the same summaries. Nothing is typed twice:
a number in the report is read from a summary, so the two cannot drift.

A figure whose summary is missing stops the report with its path named,
unless the figure is marked pending (with the reason), and a pending figure
whose summaries all exist stops it too (remove the mark). Costs (runs, node
updates, wall time) are read from the committed run directories' series.h5.

usage: make_report.py [--check] [--spec FILE] [--root DIR] [--out FILE]
  --check  fail if the report would change (the committed one is stale)
  --spec   the report's toml (default paper/report.toml; its template beside it)
  --root   the folder the toml's paths start from (default the repository)
  --out    the report written (default paper/README.md)
"""
import json
import math
import os
import re
import sys
import tomllib

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)


class ReportError(Exception):
    pass


# --- values from summaries -------------------------------------------------


def _cell(text):
    """A table cell: a '|' in the text (|z0 - z_eq|) would end the cell."""
    return str(text).replace("|", "\\|")

def _select(node, part, where):
    """One path step: key, key[N], key[*], key[field=value]."""
    m = re.fullmatch(r"([A-Za-z0-9_]*)((?:\[[^\]]*\])*)", part)
    if not m:
        raise ReportError(f"{where}: bad path step '{part}'")
    key, filters = m.group(1), re.findall(r"\[([^\]]*)\]", m.group(2))
    if key:
        if isinstance(node, list):
            node = [_select(n, key, where) for n in node]
        elif not isinstance(node, dict) or key not in node:
            raise ReportError(f"{where}: no '{key}'")
        else:
            node = node[key]
    for f in filters:
        if not isinstance(node, list):
            raise ReportError(f"{where}: [{f}] on a value that is not a list")
        if f == "*":
            continue
        if re.fullmatch(r"-?\d+", f):
            node = node[int(f)]
            continue
        field, _, want = f.partition("=")
        hits = [n for n in node if isinstance(n, dict) and _matches(n.get(field), want)]
        node = hits[0] if len(hits) == 1 else hits
    return node


def _matches(v, want):
    if isinstance(v, bool):
        return str(v).lower() == want.lower()
    if isinstance(v, (int, float)):
        try:
            return math.isclose(float(v), float(want), rel_tol=1e-9, abs_tol=1e-12)
        except ValueError:
            return False
    return str(v) == want


def _value(summaries, expr, where):
    """'key:path' or 'count(key:path)', 'min(...)', 'max(...)', 'mean(...)'."""
    m = re.fullmatch(r"(count|min|max|mean|sum)\((.*)\)", expr.strip())
    fn, inner = (m.group(1), m.group(2)) if m else (None, expr.strip())
    key, sep, path = inner.partition(":")
    if not sep:
        raise ReportError(f"{where}: '{expr}': give SUMMARY:PATH")
    if key not in summaries:
        raise ReportError(f"{where}: no summary named '{key}' in this figure")
    node = summaries[key]
    for part in [p for p in re.split(r"\.(?![^\[]*\])", path) if p]:
        node = _select(node, part, f"{where} ({expr})")
    if fn is None:
        return node
    vals = node if isinstance(node, list) else [node]
    if fn == "count":
        return len(vals)
    nums = [float(v) for v in vals if isinstance(v, (int, float)) and not isinstance(v, bool)]
    if not nums:
        raise ReportError(f"{where}: {fn}() of no numbers ({expr})")
    return {"min": min, "max": max, "sum": sum, "mean": lambda x: sum(x) / len(x)}[fn](nums)


def _fmt(v, spec=""):
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, float):
        return format(v, spec or ".4g")
    if isinstance(v, list):
        return "[" + ", ".join(_fmt(x, spec) for x in v) + "]"
    if v is None:
        return "—"
    return format(v, spec) if spec else str(v)


def _fill(text, summaries, where):
    """{{SUMMARY:PATH|fmt}} and {{count(SUMMARY:PATH)}} fields."""
    def one(m):
        expr, _, spec = m.group(1).partition("|")
        return _fmt(_value(summaries, expr, where), spec.strip())
    return re.sub(r"\{\{([^{}]+)\}\}", one, text)


def _verdict(rule, within, value, where):
    if rule is None:
        return "not evaluated"
    env = {"value": value, "abs": abs, "min": min, "max": max, "len": len, "all": all, "any": any, "sum": sum, "range": range, "set": set,
           "as_list": lambda v: v if isinstance(v, list) else [v]}
    try:
        # env as globals: a generator in a rule sees value (locals do not reach nested scopes)
        if eval(rule, {"__builtins__": {}, **env}):
            return "agrees"
        if within and eval(within, {"__builtins__": {}, **env}):
            return "agrees within the resolution error"
    except Exception as e:  # a rule that cannot be evaluated is a report error, not a verdict
        raise ReportError(f"{where}: rule '{rule}' on {value!r}: {e}")
    return "disagrees"


# --- costs from the run directories ----------------------------------------

def _cost(results_dirs):
    os.environ.setdefault("HDF5_USE_FILE_LOCKING", "FALSE")  # a run still writing its file is skipped, not waited for
    import h5py  # Debian python3-h5py (make deps)
    # The committed runs only (in a git checkout): the report describes what
    # the repository holds, the same on a fresh clone as here.
    import subprocess
    try:
        tracked = set(subprocess.run(["git", "-C", ROOT, "ls-files", "--", *results_dirs], capture_output=True,
                                     text=True, check=True).stdout.split("\n"))
    except (OSError, subprocess.CalledProcessError):
        tracked = None
    runs, updates, wall, threads = 0, 0.0, 0.0, set()
    for d in results_dirs:
        path = os.path.join(ROOT, d)
        if not os.path.isdir(path):
            raise ReportError(f"results folder {d} is missing")
        for name in sorted(os.listdir(path)):
            f = os.path.join(path, name, "series.h5")
            if not os.path.isfile(f) or (tracked is not None and os.path.join(d, name, "series.h5") not in tracked):
                continue
            try:
                h = h5py.File(f, "r")
            except OSError:
                continue
            with h:
                a = h.attrs
                status = a.get("status", b"finished")  # runs older than the attribute are finished (README)
                if (status.decode() if isinstance(status, bytes) else status) not in ("finished", "failed"):
                    continue
                runs += 1
                n = 1.0
                for k in ("nodes_x", "nodes_y", "nodes_z"):
                    n *= float(a.get(k, 0))
                if n == 0:  # runs older than the nodes_* attributes: the derived text has the lattice
                    text = a.get("derived", b"")
                    m = re.search(r"lattice\s+(\d+) x (\d+) x (\d+) nodes", text.decode() if isinstance(text, bytes) else text)
                    n = float(m.group(1)) * float(m.group(2)) * float(m.group(3)) if m else 0.0
                updates += n * float(a.get("steps_done", 0))
                wall += float(a.get("wall_seconds_total", a.get("wall_seconds", 0)))
                threads.add(int(a.get("threads", 0)))
    return runs, updates, wall, threads


def _hours(s):
    return f"{s / 3600:.1f} h" if s >= 5400 else f"{s / 60:.0f} min"


# --- the report ------------------------------------------------------------

def build(spec_path):
    global HERE
    HERE = os.path.dirname(os.path.abspath(spec_path))
    with open(spec_path, "rb") as f:
        spec = tomllib.load(f)
    rows, sections = [], {}
    for fig in spec["figure"]:
        fid, where = fig["id"], f"report.toml figure {fig['id']}"
        pending = fig.get("pending", "")
        summaries = {}
        wanted = fig.get("summaries", {})
        for key, rel in wanted.items():
            path = os.path.join(ROOT, rel)
            if not os.path.isfile(path):
                if pending:
                    continue
                raise ReportError(f"{where}: summary '{key}' missing: {rel} (run `make {fid.replace('fig0', 'fig')}` "
                                  f"or mark the figure pending, with the reason)")
            with open(path) as f:
                summaries[key] = json.load(f)
        if pending and wanted and len(summaries) == len(wanted):
            raise ReportError(f"{where}: marked pending, but every summary it names exists: remove the mark")
        claims = []
        for c in fig.get("claim", []):
            cw = f"{where} claim '{c['claim']}'"
            short = c.get("tier", fig.get("tier_short", fig.get("tier", "")))
            # In a pending figure a claim is judged when the summary its value reads is there.
            source = re.sub(r"^\w+\(", "", c.get("value", "")).partition(":")[0]
            if c.get("pending") or (pending and source not in summaries):
                claims.append((c["claim"], c["paper"], c.get("pending", "—"), "not run", short))
                continue
            value = _value(summaries, c["value"], cw) if "value" in c else None
            ours = _fill(c["ours"], summaries, cw) if "ours" in c else _fmt(value)
            claims.append((c["claim"], c["paper"], ours, _verdict(c.get("agrees"), c.get("within"), value, cw), short))
        # Statements the analyses judge themselves, with their own rules.
        for key in fig.get("statements_from", []):
            if key not in summaries:
                continue
            for st in summaries[key].get("paper_statements", []):
                ours = st.get("ours")
                ours = _fmt(ours) if not isinstance(ours, str) else ours
                verdict = ("not evaluated" if st.get("evaluated") is False or st.get("agrees") is None
                           else "agrees" if st["agrees"] else "disagrees")
                claims.append((st["claim"], st["paper"], ours + f" ({st.get('rule', '')})", verdict,
                               fig.get("tier_short", fig.get("tier", ""))))
        for cl in claims:
            rows.append((fid,) + cl)
        # The figure's section: text, plots, tier, convergence, cost, its claims.
        sec = [f"## {fig['title']}\n", f"Details: [`{fig['readme']}`]({os.path.relpath(os.path.join(ROOT, fig['readme']), HERE)}).\n"]
        if pending:
            sec.append(f"**Not run yet**: {pending}\n")
        if fig.get("text"):
            sec.append(_fill(fig["text"].strip(), summaries, where) + "\n")
        present = [p for p in fig.get("plots", []) if os.path.isfile(os.path.join(ROOT, p))]
        for p in present:
            sec.append(f"![{fid}]({os.path.relpath(os.path.join(ROOT, p), HERE)})\n")
        if fig.get("tier"):
            sec.append(f"- **Tier**: {fig['tier']}")
        if fig.get("convergence"):
            sec.append(f"- **Convergence**: {_fill(fig['convergence'].strip(), summaries, where)}")
        if fig.get("results"):
            n, upd, wall, thr = _cost(fig["results"]) if not pending or all(
                os.path.isdir(os.path.join(ROOT, d)) for d in fig["results"]) else (0, 0, 0, set())
            if n:
                sec.append(f"- **Cost**: {n} runs, {upd:.3g} node updates, {_hours(wall)} of wall time "
                           f"({'/'.join(str(t) for t in sorted(thr))} thread{'s' if max(thr) > 1 else ''} per run; "
                           f"{', '.join(fig['results'])})")
        if fig.get("plots") and not present:
            sec.append("(no plot yet)\n")
        if claims:
            sec.append("\n| claim | paper | ours | verdict |\n|---|---|---|---|")
            for cl in claims:
                sec.append("| " + " | ".join(_cell(x) for x in cl[:4]) + " |")
        sections[fid] = "\n".join(sec) + "\n"
    counts = {}
    for r in rows:
        counts[r[4]] = counts.get(r[4], 0) + 1
    table = ["| figure | claim | paper | ours | tier | verdict |", "|---|---|---|---|---|---|"]
    for fid, claim, paper, ours, verdict, tier in rows:
        link = next(f"[{f['id']}]({os.path.relpath(os.path.join(ROOT, f['readme']), HERE)})"
                    for f in spec["figure"] if f["id"] == fid)
        table.append(f"| {link} | {_cell(claim)} | {_cell(paper)} | {_cell(ours)} | {_cell(tier)} | **{verdict}** |")
    tally = ", ".join(f"{n} {v}" for v, n in sorted(counts.items()))
    with open(os.path.join(HERE, spec.get("template", "report.md.in"))) as f:
        text = f.read()
    text = text.replace("{{claims_table}}", "\n".join(table)).replace("{{claims_tally}}", tally)
    for fid, sec in sections.items():
        text = text.replace("{{section:" + fid + "}}", sec)
    left = re.findall(r"\{\{[^{}]*\}\}", text)
    if left:
        raise ReportError(f"report.md.in: fields nobody fills: {', '.join(sorted(set(left)))}")
    return "<!-- Written by paper/make_report.py (make paper) from report.toml, report.md.in and the summaries: edit those, not this. -->\n" + text


def main(argv):
    global ROOT
    import argparse
    ap = argparse.ArgumentParser(description="the reproduction report from the figures' summaries")
    ap.add_argument("--check", action="store_true")
    ap.add_argument("--spec", default=os.path.join(HERE, "report.toml"))
    ap.add_argument("--root", default=ROOT)
    ap.add_argument("--out", default=os.path.join(HERE, "README.md"))
    args = ap.parse_args(argv)
    ROOT = os.path.abspath(args.root)
    check = args.check
    try:
        text = build(args.spec)
    except (ReportError, OSError, tomllib.TOMLDecodeError, KeyError) as e:
        print(f"make paper: {e}", file=sys.stderr)
        return 1
    out = args.out
    old = open(out).read() if os.path.isfile(out) else ""
    if check:
        if old != text:
            print(f"make paper: {out} differs from what the summaries give: run `make paper`", file=sys.stderr)
            return 1
        print(f"{out} is up to date with the summaries")
        return 0
    tmp = out + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, out)
    print(f"make paper: {out} ({text.count(chr(10))} lines)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
