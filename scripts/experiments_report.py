#!/usr/bin/env python3
"""Tables and plots for docs/experiments.md from the JSON that scripts/experiments writes (the
standard library only: statistics by hand, plots as SVG)."""
import json
import math
import sys
from pathlib import Path

CONDITIONS = ["facing", "threatened", "tired", "near_ropes", "in_range", "opening"]


def load(path):
    return json.load(open(path))["perBout"]


def thrown(s):
    return sum(p["thrown"] for p in s["punches"].values())


def per_bout(bouts, fn):
    return [(fn(b["red"]) + fn(b["blue"])) / 2 for b in bouts]


def mean_ci(v):
    n = len(v)
    m = sum(v) / n
    sd = math.sqrt(sum((x - m) ** 2 for x in v) / (n - 1)) if n > 1 else 0
    return m, 1.96 * sd / math.sqrt(n)


def welch(a, b):
    ma, ea = mean_ci(a)
    mb, eb = mean_ci(b)
    se = math.sqrt((ea / 1.96) ** 2 + (eb / 1.96) ** 2)
    return (ma - mb) / se if se > 0 else float("inf")


def wilson(k, n):
    if n == 0:
        return 0, 0, 0
    z = 1.96
    p = k / n
    d = 1 + z * z / n
    c = (p + z * z / (2 * n)) / d
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    return p, c - h, c + h


def svg_lines(path, title, series, ylabel, log=False, xlabel="bout"):
    """series: list of (name, colour, [y...]); x is the index."""
    W, H, L, B, T, Rr = 720, 360, 60, 40, 30, 150
    ys = [y for _, _, v in series for y in v]
    tf = (lambda y: math.log10(y)) if log else (lambda y: y)
    lo, hi = min(map(tf, ys)), max(map(tf, ys))
    if hi - lo < 1e-9:
        hi = lo + 1
    n = max(len(v) for _, _, v in series)
    X = lambda i: L + (W - L - Rr) * i / max(n - 1, 1)
    Y = lambda y: H - B - (H - B - T) * (tf(y) - lo) / (hi - lo)
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" font-family="sans-serif" font-size="12">',
           f'<rect width="{W}" height="{H}" fill="white"/>',
           f'<text x="{L}" y="18" font-size="14">{title}</text>',
           f'<line x1="{L}" y1="{H-B}" x2="{W-Rr}" y2="{H-B}" stroke="black"/>',
           f'<line x1="{L}" y1="{T}" x2="{L}" y2="{H-B}" stroke="black"/>',
           f'<text x="{(L+W-Rr)/2}" y="{H-8}" text-anchor="middle">{xlabel}</text>',
           f'<text x="14" y="{(T+H-B)/2}" transform="rotate(-90 14 {(T+H-B)/2})" text-anchor="middle">{ylabel}</text>']
    for k in range(5):
        v = lo + (hi - lo) * k / 4
        y = Y(10 ** v if log else v)
        label = f"{10 ** v:.2g}" if log else f"{v:.3g}"
        out.append(f'<line x1="{L-4}" y1="{y:.1f}" x2="{L}" y2="{y:.1f}" stroke="black"/><text x="{L-6}" y="{y+4:.1f}" text-anchor="end">{label}</text>')
    for k in range(5):
        i = (n - 1) * k / 4
        out.append(f'<text x="{X(i):.1f}" y="{H-B+16}" text-anchor="middle">{int(i)}</text>')
    for j, (name, colour, v) in enumerate(series):
        pts = " ".join(f"{X(i):.1f},{Y(y):.1f}" for i, y in enumerate(v))
        out.append(f'<polyline fill="none" stroke="{colour}" stroke-width="1.6" points="{pts}"/>')
        out.append(f'<line x1="{W-Rr+10}" y1="{T+18*j}" x2="{W-Rr+30}" y2="{T+18*j}" stroke="{colour}" stroke-width="2"/>'
                   f'<text x="{W-Rr+36}" y="{T+18*j+4}">{name}</text>')
    out.append("</svg>")
    Path(path).write_text("\n".join(out) + "\n")


def smooth(v, w=20):
    return [sum(v[max(0, i - w + 1):i + 1]) / len(v[max(0, i - w + 1):i + 1]) for i in range(len(v))]


def realism_section(out):
    """(d): the meter's checks per shipped pairing (sim over all bouts, and the replays pooled by
    minutes), with the wins and stoppages and a 95% Wilson interval on the share of decided bouts won."""
    print("\n## (d) realism of the shipped pairings (docs/realism.md)")
    runs = [("boxer vs puncher", "boxer_puncher", "boxer"), ("grinder vs puncher", "grinder_puncher", "grinder")]
    sims, replays = {}, {}
    for title, key, red in runs:
        path = out / f"d_{key}.json"
        if not path.exists():
            return
        d = json.load(open(path))
        sims[title] = d
        reps = []
        for seed in (1, 2, 3):
            rp = out / f"d_replay_{red}_{seed}.json"
            if rp.exists():
                j = json.load(open(rp))
                reps.append(j.get("realism", j))
        replays[title] = reps
    names = list(sims)
    first = sims[names[0]]["summary"]["realism"]["measures"]
    print("| measure | target | " + " | ".join(f"{n} ({sims[n]['summary']['bouts']} bouts)" for n in names) +
          " | " + " | ".join(f"{n}, replays (3 x 60 s)" for n in names) + " |")
    print("|---|---|" + "---|" * (2 * len(names)))
    for key, m in first.items():
        row = [m["label"], m.get("target") or ""]
        for n in names:
            v = sims[n]["summary"]["realism"]["measures"][key]
            row.append(f"{v['value']:.2f}{'' if v.get('pass', True) or not v.get('target') else ' (fail)'}")
        for n in names:
            vals = [r["measures"][key]["value"] for r in replays[n] if "measures" in r and key in r["measures"]]
            row.append(" / ".join(f"{x:.1f}" for x in vals) if vals else "n/a")
        print("| " + " | ".join(row) + " |")
    print("\n| pairing | red wins | blue wins | draws | KO | TKO | share of decided bouts won by the winner (95% CI) |")
    print("|---|---|---|---|---|---|---|")
    for n in names:
        s = sims[n]["summary"]
        w = s["wins"]
        decided = w["red"] + w["blue"]
        k = max(w["red"], w["blue"])
        p, lo, hi = wilson(k, decided)
        print(f"| {n} | {w['red']} | {w['blue']} | {w['draw']} | {s['methods']['ko']} | {s['methods'].get('tko', 0)} | "
              f"{p:.2f} ({lo:.2f}-{hi:.2f}) |")


def main():
    d, img = Path(sys.argv[1]), Path(sys.argv[2])
    print("## (a) learning with and without the recover punishment")
    a = {k: load(d / f"a_{k}.json") for k in ("punished", "unpunished")}
    n = len(a["punished"])
    late = slice(n // 2, n)
    rows = {}
    for k, bouts in a.items():
        rows[k] = {
            "recover share": per_bout(bouts, lambda s: s["intentionShare"]["recover"]),
            "apart share": per_bout(bouts, lambda s: s["apartShare"]),
            "punches thrown per boxer": per_bout(bouts, thrown),
            "landed per boxer": per_bout(bouts, lambda s: sum(p["landedHead"] + p["landedBody"] for p in s["punches"].values())),
            "tired adjustment": per_bout(bouts, lambda s: s["adjustments"]["tired"]),
        }
    print(f"| over bouts {n//2}-{n-1} (mean, 95% CI) | with punishment | without | Welch t |")
    print("|---|---|---|---|")
    for key in rows["punished"]:
        p, u = rows["punished"][key][late], rows["unpunished"][key][late]
        mp, ep = mean_ci(p)
        mu, eu = mean_ci(u)
        print(f"| {key} | {mp:.3f} ± {ep:.3f} | {mu:.3f} ± {eu:.3f} | {welch(u, p):+.1f} |")
    for k in ("punished", "unpunished"):
        first, last = rows[k]["recover share"][:n // 10], rows[k]["recover share"][-(n // 10):]
        print(f"{k}: recover share first {n//10} bouts {mean_ci(first)[0]:.3f}, last {n//10} {mean_ci(last)[0]:.3f}; "
              f"thrown {mean_ci(rows[k]['punches thrown per boxer'][:n//10])[0]:.1f} -> {mean_ci(rows[k]['punches thrown per boxer'][-(n//10):])[0]:.1f}")
    svg_lines(img / "standoff.svg", "Learning boxers: share of time recovering (20-bout running mean)",
              [("with punishment", "#1f77b4", smooth(rows["punished"]["recover share"])),
               ("without", "#d62728", smooth(rows["unpunished"]["recover share"]))], "recover share")

    print("\n## (b) archetypes (win rate of the row against the column, both corners pooled; 95% Wilson CI)")
    names = ["grinder", "boxer", "puncher"]
    print("| | " + " | ".join(names) + " |")
    print("|---|" + "---|" * len(names))
    for r in names:
        cells = []
        for c in names:
            if r == c:
                cells.append("—")
                continue
            wins = decided = draws = kos = total = 0
            for red, blue, me in ((r, c, "red"), (c, r, "blue")):
                for b in load(d / f"b_{red}_{blue}.json"):
                    total += 1
                    if b["winner"] == "draw":
                        draws += 1
                        continue
                    decided += 1
                    wins += b["winner"] == me
                    kos += b["method"] == "ko"
            p, lo, hi = wilson(wins, decided)
            cells.append(f"{p:.2f} [{lo:.2f}, {hi:.2f}] ({total} bouts, {draws} draws, {kos} KO)")
        print(f"| {r} | " + " | ".join(cells) + " |")

    print("\n## (c) a boxer learning against the puncher")
    c = load(d / "c_boxer_puncher.json")
    for who in ("red", "blue"):
        first = c[0][who]["adjustments"]
        last = c[-1][who]["adjustments"]
        print(f"{who}: " + ", ".join(f"{k} {first[k]:.3f} -> {last[k]:.3f}" for k in CONDITIONS))
    colours = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b"]
    svg_lines(img / "adjustments.svg", "The boxer's adjustments over bouts against the puncher (log scale)",
              [(k, colours[i], [b["red"]["adjustments"][k] for b in c]) for i, k in enumerate(CONDITIONS)],
              "adjustment alpha", log=True)
    print(f"wrote {img / 'standoff.svg'} and {img / 'adjustments.svg'}")
    realism_section(d)


if __name__ == "__main__":
    main()
