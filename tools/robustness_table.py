#!/usr/bin/env python3
"""Sweep JSONs (bench --sweep --out) to one CSV and a markdown table on stdout.

  tools/robustness_table.py a.json b.json ... [--csv out.csv]
Standard library only."""
import argparse
import csv
import json
import sys


def rows(paths):
    for path in paths:
        with open(path) as f:
            sweep = json.load(f)
        for p in sweep["points"]:
            s, v = p["summary"], p["vision"]
            # Below 10 matches a point has no interval ("ci95": null, "n too small").
            h = s["home"]["goals_per_match"]["ci95"] or [None, None]
            w = s["away"]["goals_per_match"]["ci95"] or [None, None]
            yield {
                "parameter": sweep["parameter"],
                "value": p["value"],
                "matches": s["matches"],
                "home": s["home"]["controller"],
                "home_goals": s["home"]["goals_per_match"]["mean"],
                "home_lo": h[0],
                "home_hi": h[1],
                "away": s["away"]["controller"],
                "away_goals": s["away"]["goals_per_match"]["mean"],
                "away_lo": w[0],
                "away_hi": w[1],
                "ball_rmse_mm": v["ball_rmse_mm"]["mean"],
                "robot_rmse_mm": v["robot_rmse_mm"]["mean"],
                "ball_found_rate": v["ball_found_rate"],
                "robots_per_frame": v["robots_per_frame"],
                "coasting_share": v["coasting_share"],
            }


def interval(mean, lo, hi):
    if lo is None:
        return "{:.2f} (n too small)".format(mean)
    return "{:.2f} [{:.2f}, {:.2f}]".format(mean, lo, hi)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("sweeps", nargs="+")
    ap.add_argument("--csv")
    a = ap.parse_args()
    table = list(rows(a.sweeps))
    if a.csv:
        with open(a.csv, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(table[0].keys()))
            w.writeheader()
            for r in table:
                w.writerow({k: (f"{x:.4g}" if isinstance(x, float) else x) for k, x in r.items()})
    print("| parameter | value | matches | fuzzy goals/match [95% CI] | proportional goals/match "
          "[95% CI] | ball error RMS mm | robot error RMS mm | ball found | robots seen per frame "
          "| coasting |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for r in table:
        home = interval(r["home_goals"], r["home_lo"], r["home_hi"])
        away = interval(r["away_goals"], r["away_lo"], r["away_hi"])
        if r["home"] != "fuzzy":  # label columns by controller, whichever side it played
            home, away = away, home
        print("| {} | {:g} | {} | {} | {} | {:.1f} | {:.1f} | {:.1%} | {:.2f} | {:.1%} |".format(
            r["parameter"], r["value"], r["matches"], home, away, r["ball_rmse_mm"],
            r["robot_rmse_mm"], r["ball_found_rate"], r["robots_per_frame"],
            r["coasting_share"]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
