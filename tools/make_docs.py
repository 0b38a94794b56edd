#!/usr/bin/env python3
"""Docs that cannot drift: every number, sample output and figure in README.md and docs/
that a command gives is a generated block, made by that command from the current build.

  make_docs.py update SOCCERBENCH [--all] [--only NAME ...]  rewrite the blocks in place
  make_docs.py check SOCCERBENCH                            the cheap blocks are what the
                                                            binary gives now (ctest docs.check)
  make_docs.py selftest SOCCERBENCH                         check fails on a README edited to
                                                            a wrong score (ctest docs.selftest)
  make_docs.py options SOCCERBENCH                          every option the docs show exists
                                                            in its command's --help (docs.options)

A block is `<!-- gen:NAME -->text<!-- /gen:NAME -->`, inline or over lines; NAME is one of
GENERATORS below. Cheap generators (a few seconds: the seed-1 match, the scenario list,
the bad-input count) are checked by ctest; expensive ones (200-match benches, ablations)
run only with `update --all`, and their blocks name the command that made them. Figures
are written by `update` (not compared: PNG bytes depend on the encoder's version).
"""
import difflib
import glob
import json
import os
import re
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DOCS = ["README.md"] + sorted(glob.glob(os.path.join(ROOT, "docs", "*.md"))) + sorted(
    glob.glob(os.path.join(ROOT, "docs", "notes", "*.md")))
BLOCK = re.compile(r"<!-- gen:([a-z0-9_]+) -->(.*?)<!-- /gen:\1 -->", re.S)


class Context:
    """The binary and the outputs of the commands run so far (each runs once)."""

    def __init__(self, binary):
        self.binary = os.path.abspath(binary)
        self.cache = {}

    def run(self, args, cwd=ROOT):
        key = tuple(args)
        if key not in self.cache:
            p = subprocess.run([self.binary] + args, cwd=cwd, capture_output=True, text=True)
            if p.returncode != 0:
                sys.exit("make_docs: soccerbench %s failed (exit %d): %s" %
                         (" ".join(args), p.returncode, p.stderr.strip()))
            self.cache[key] = p.stdout
        return self.cache[key]

    def json(self, args):
        return json.loads(self.run(args))

    def seed1(self):
        """The README's example: the default match, seed 1 (vision mode, 300 s)."""
        return self.json(["match", "--seed", "1", "--json"])


# --- cheap generators -----------------------------------------------------------------


def rounded(value, digits=3):
    """value with every float rounded for reading (the record itself keeps full precision)."""
    if isinstance(value, float):
        return round(value, digits)
    if isinstance(value, dict):
        return {k: rounded(v, digits) for k, v in value.items()}
    if isinstance(value, list):
        return [rounded(v, digits) for v in value]
    return value


def compact(value, keep):
    """A JSON object on one line with only the keys in keep (others become ...)."""
    parts = ['"%s": %s' % (k, json.dumps(rounded(value[k]))) for k in keep if k in value]
    if len(keep) < len(value):
        parts.append("...")
    return "{" + ", ".join(parts) + "}"


def gen_seed1_json(ctx):
    r = ctx.seed1()
    run_keys = ["version", "base_seed", "matches", "duration_s", "mode", "home", "away",
                "latency_ms", "predictor", "calibration"]
    side_keys = ["controller", "color", "goals", "shots", "shots_on_target", "possession",
                 "time_to_first_shot_s"]
    vision_keys = ["ball_rmse_mm", "ball_p95_mm", "robot_rmse_mm", "heading_rmse_deg",
                   "ball_found_rate", "window_hit_rate"]
    lines = ['{"run": ' + compact(r["run"], run_keys) + ",",
             ' "seed": %d, "swapped": %s,' % (r["seed"], json.dumps(r["swapped"])),
             ' "home": ' + compact(r["home"], side_keys) + ",",
             ' "away": ' + compact(r["away"], ["controller", "color", "goals", "shots"]) + ",",
             ' "frames": %d, "kickoffs": %d, "free_balls": %d,' % (
                 r["frames"], r["kickoffs"], r["free_balls"]),
             ' "vision": ' + compact(r["vision"], vision_keys) + ",",
             ' "predictor": {...}, "goals": [%s, ...],' % json.dumps(rounded(r["goals"][0]))
             if r["goals"] else ' "predictor": {...}, "goals": [],',
             ' "final_hash": "...", "timing": {...}}']
    return "\n```json\n" + "\n".join(lines) + "\n```\n"


def score(r):
    return "%d : %d" % (r["home"]["goals"], r["away"]["goals"])


def gen_seed1_score(ctx):
    r = ctx.seed1()
    return "%s (%s : %s)" % (score(r), r["home"]["controller"], r["away"]["controller"])


def first_goal_window(r, length_s=15.0):
    """Figure 5's window: the length_s seconds up to just after the first pair of goals that
    fit in one window (else the first goal), so the picture has goals in it."""
    times = [g["time_s"] for g in r["goals"]]
    if not times:
        return 0.0, length_s
    end = times[0]
    for a, b in zip(times, times[1:]):
        if b - a <= length_s - 2.0 and a >= length_s:
            end = b
            break
    end = min(end + 1.0, r["run"]["duration_s"])
    return max(0.0, end - length_s), end


def gen_figure5_caption(ctx):
    r = ctx.seed1()
    t0, t1 = first_goal_window(r)
    inside = [g for g in r["goals"] if t0 <= g["time_s"] <= t1]
    goals = ", ".join("%s at %.1f s" % (g["team"], g["time_s"]) for g in inside)
    return ("Figure 5 of the paper, from the default match (`soccerbench match --seed 1 --plot "
            "orbit.png --plot-range %g:%g`): ball path with the predicted points, robot orbits "
            "per team, goals marked with their times (%s)." % (round(t0, 1), round(t1, 1), goals))


def gen_scenario_table(ctx):
    files = sorted(os.path.relpath(f, ROOT) for f in glob.glob(os.path.join(ROOT, "scenarios",
                                                                            "*.yaml")))
    rows = ctx.run(["scenario", "--list"] + files)
    return ("\n| scenario | what | mode | seeds | duration | checks | must fail with |\n"
            "|---|---|---|---|---|---|---|\n" + rows)


def gen_bad_input_count(ctx):
    sys.path.insert(0, os.path.join(ROOT, "tests", "tools"))
    import bad_input  # noqa: E402 (the case list is the single source)
    return str(len(bad_input.CASES))


def gen_scenario_count(ctx):
    return str(len(glob.glob(os.path.join(ROOT, "scenarios", "*.yaml"))))


EXAMPLE_USE = {
    "match.yaml": "soccerbench match --config config/examples/match.yaml --json",
    "controller.yaml": "soccerbench match --home-config config/examples/controller.yaml",
    "ours.yaml": "soccerbench match --pattern config/examples/ours.yaml --json",
    "samples.yaml": "soccerbench render --seed 1 --time 0 --out frame.png && soccerbench colors "
                    "--image frame.png --samples config/examples/samples.yaml --out colors.yaml",
    "tilted_camera.yaml": "soccerbench render --camera config/examples/tilted_camera.yaml "
                          "--seed 5 --time 4 --out frame.png",
    "tilted_points.yaml": "soccerbench calibrate --points config/examples/tilted_points.yaml "
                          "--out calib.yaml",
}


def gen_example_files(ctx):
    """Each file of config/examples/ with the command that uses it (the test
    VideoTruthTest.EveryExampleFileWorksWithItsReadmeCommand runs them)."""
    out = ["\n"]
    for path in sorted(glob.glob(os.path.join(ROOT, "config", "examples", "*.yaml"))):
        name = os.path.basename(path)
        if name not in EXAMPLE_USE:
            sys.exit("make_docs: config/examples/%s has no command in EXAMPLE_USE" % name)
        with open(path, encoding="utf-8") as f:
            body = f.read()
        out.append("<details><summary><code>config/examples/%s</code>: <code>%s</code></summary>"
                   "\n\n```yaml\n%s```\n</details>\n" % (name, EXAMPLE_USE[name], body))
    return "\n".join(out)


# --- figures (written by update, never compared) --------------------------------------


def fig_orbit(ctx):
    t0, t1 = first_goal_window(ctx.seed1())
    ctx.run(["match", "--seed", "1", "--plot", os.path.join(ROOT, "docs", "figures", "orbit.png"),
             "--plot-range", "%g:%g" % (round(t0, 1), round(t1, 1))])


# --- expensive generators (update --all) ----------------------------------------------


def ci(x):
    lo, hi = x["ci95"]
    return "%+.2f (%+.2f … %+.2f)" % (x["mean"], lo, hi)


def per_side(x):
    if x.get("ci95") is None:
        return "%.2f (n too small)" % x["mean"]
    return "%.2f (%.2f – %.2f)" % (x["mean"], x["ci95"][0], x["ci95"][1])


def bench_row(ctx, mode):
    s = ctx.json(["bench", "--matches", "200", "--jobs", "2", "--duration", "300", "--mode",
                  mode, "--seed", "1", "--json"])
    h, a = s["home"], s["away"]
    return "| %s | %s | %s | **%s** | %d / %d / %d | %.1f %% / %.1f %% |" % (
        mode, per_side(h["goals_per_match"]), per_side(a["goals_per_match"]),
        ci(s["difference_home_minus_away"]), s["home_wins"], s["draws"], s["home_losses"],
        100 * h["conversion"], 100 * a["conversion"])


def gen_bench_goal_rate(ctx):
    return ("\n```sh\nsoccerbench bench --matches 200 --jobs 2 --duration 300 --mode MODE "
            "--seed 1 --json\n```\n\n"
            "| mode | fuzzy goals/match (95 % CI) | proportional | paired difference (95 % CI) "
            "| fuzzy W/D/L | conversion F / P |\n|---|---|---|---|---|---|\n" +
            bench_row(ctx, "truth") + "\n" + bench_row(ctx, "vision") + "\n")


def ablate(ctx, design):
    return ctx.json(["ablate", os.path.join("config", "ablations", design + ".yaml"), "--jobs",
                     "2", "--json"])


def effect(report, factor, level):
    for e in report["effects"]:
        if e["factor"] == factor and str(e["level"]) == level:
            return e
    sys.exit("make_docs: no effect %s=%s in the ablation report" % (factor, level))


def gen_headline_equal_arrival(ctx):
    e = effect(ablate(ctx, "arrival"), "motion", "fuzzy")
    return "%+.2f goals a match more (95 %% %+.2f … %+.2f)" % (e["mean"], e["ci95"][0],
                                                              e["ci95"][1])


GENERATORS = {
    # name: (function, cost); cost "cheap" is checked by ctest, "expensive" needs --all
    "seed1_json": (gen_seed1_json, "cheap"),
    "seed1_score": (gen_seed1_score, "cheap"),
    "figure5_caption": (gen_figure5_caption, "cheap"),
    "scenario_table": (gen_scenario_table, "cheap"),
    "scenario_count": (gen_scenario_count, "cheap"),
    "bad_input_count": (gen_bad_input_count, "cheap"),
    "example_files": (gen_example_files, "cheap"),
    "bench_goal_rate": (gen_bench_goal_rate, "expensive"),
    "headline_equal_arrival": (gen_headline_equal_arrival, "expensive"),
}
FIGURES = {"orbit": fig_orbit}


def render(ctx, text, path, names=None, costs=("cheap",)):
    """text with each block whose generator is selected regenerated."""

    def sub(m):
        name = m.group(1)
        if name not in GENERATORS:
            sys.exit("make_docs: %s: unknown block gen:%s" % (path, name))
        fn, cost = GENERATORS[name]
        if cost not in costs or (names and name not in names):
            return m.group(0)
        return "<!-- gen:%s -->%s<!-- /gen:%s -->" % (name, fn(ctx), name)

    return BLOCK.sub(sub, text)


def doc_paths():
    return [p if os.path.isabs(p) else os.path.join(ROOT, p) for p in DOCS]


def update(ctx, names, everything):
    costs = ("cheap", "expensive") if everything else ("cheap",)
    for path in doc_paths():
        with open(path, encoding="utf-8") as f:
            old = f.read()
        new = render(ctx, old, path, names, costs)
        if new != old:
            tmp = path + ".tmp"
            with open(tmp, "w", encoding="utf-8") as f:
                f.write(new)
            os.replace(tmp, path)
            print("make_docs: updated", os.path.relpath(path, ROOT))
    for name, fn in FIGURES.items():
        if not names or name in names:
            fn(ctx)
            print("make_docs: wrote figure", name)


def check(ctx, paths=None):
    """0 when every cheap block is what the binary gives now, else 1 with a diff."""
    bad = 0
    for path in paths or doc_paths():
        with open(path, encoding="utf-8") as f:
            old = f.read()
        new = render(ctx, old, path)
        if new != old:
            bad += 1
            rel = os.path.relpath(path, ROOT)
            sys.stdout.writelines(difflib.unified_diff(
                old.splitlines(True), new.splitlines(True), rel + " (in the repository)",
                rel + " (from the binary)"))
    if bad:
        print("make_docs: %d file(s) disagree with the binary; run tools/make_docs.py update "
              "SOCCERBENCH and commit" % bad)
        return 1
    print("make_docs: every generated block agrees with the binary")
    return 0


def selftest(ctx):
    """check must fail on a README whose seed-1 score is edited, and pass on the real one."""
    readme = os.path.join(ROOT, "README.md")
    with open(readme, encoding="utf-8") as f:
        text = f.read()
    m = re.search(r'(<!-- gen:seed1_json -->.*?"goals": )(\d+)', text, re.S)
    if not m:
        sys.exit("make_docs selftest: README.md has no seed1_json block with a score")
    wrong = text[:m.start(2)] + str(int(m.group(2)) + 1) + text[m.end(2):]
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "README.md")
        with open(path, "w", encoding="utf-8") as f:
            f.write(wrong)
        if check(ctx, [path]) == 0:
            sys.exit("make_docs selftest: a README with a wrong score passed the check")
        with open(path, "w", encoding="utf-8") as f:
            f.write(text + "\n```sh\nsoccerbench match --seed 1 --no-such-option 3\n```\n")
        if options(ctx, [path]) == 0:
            sys.exit("make_docs selftest: a README showing `match --no-such-option` passed")
    print("make_docs selftest: a README with a wrong score or an unknown option is caught")
    return check(ctx, [readme])


# --- options ---------------------------------------------------------------------------

# Options of other programs the docs show (cmake, ctest, GNU parallel, Google Benchmark, ...).
FOREIGN = re.compile(r"^(#SBATCH|cmake|ctest|parallel|git|clang-format|run-clang-tidy|taskset|python3|"
                     r"tools/make_docs\.py|sbatch|ffprobe|ffmpeg|heaptrack|perf|tools/fuzz\.sh|apt-get|sudo|cpack|"
                     r"build/\S+/benchmarks/\S+|\S*_bench|\S*_benchmark|\S*predict_error)\b")
OPTION = re.compile(r"(?<![\w-])--[a-z][a-z0-9_-]*")
# Google Benchmark's own flags, shown beside benchmark programs' figures.
FOREIGN_OPTION = re.compile(r"^--benchmark_")


def help_options(ctx, command=None):
    args = ([command] if command else []) + ["--help"]
    text = ctx.run(args)
    names = set()
    for line in text.splitlines():
        m = re.match(r"^\s{2,}(-[^\s]+)", line)
        if m:
            names.update(x for x in m.group(1).split(",") if x.startswith("--"))
    return names, text


def subcommands(ctx):
    _, text = help_options(ctx)
    subs = []
    in_subs = False
    for line in text.splitlines():
        if line.strip().upper().startswith("SUBCOMMANDS"):
            in_subs = True
            continue
        if in_subs:
            m = re.match(r"^\s{2}([a-z]+)\b", line)
            if m:
                subs.append(m.group(1))
            elif line.strip() and not line.startswith(" "):
                in_subs = False
    return subs


def code_spans(text):
    """Each shell command the text shows: fenced lines (with continuations joined) and inline
    code spans."""
    out = []
    # the bad-input table shows refused options on purpose (tests/tools/bad_input.py)
    text = re.sub(r"<!-- bad-input-table:begin.*?<!-- bad-input-table:end -->", "", text,
                  flags=re.S)
    fenced = re.findall(r"```[a-z]*\n(.*?)```", text, re.S)
    for block in fenced:
        joined = re.sub(r"\\\n\s*", " ", block)
        out.extend(line for line in joined.splitlines()
                   if line.strip() and not line.lstrip().startswith("#"))
    rest = re.sub(r"```[a-z]*\n.*?```", "", text, flags=re.S)
    out.extend(re.findall(r"`([^`\n]+)`", rest))
    return out


def options(ctx, paths=None):
    subs = subcommands(ctx)
    if not subs:
        sys.exit("make_docs options: found no subcommand in `soccerbench --help`")
    per = {s: help_options(ctx, s)[0] for s in subs}
    every = set().union(*per.values()) | help_options(ctx)[0]
    missing = []
    # An option cannot be required and have a default at once (the help would contradict
    # itself, as `tune --controller` once did).
    for sub in subs:
        text = help_options(ctx, sub)[1]
        for block in re.split(r"\n(?=\s{2}-)", text):
            if "REQUIRED" in block and re.search(r"\bdefault\b", block):
                missing.append("soccerbench %s --help: `%s` is REQUIRED and has a default" %
                               (sub, block.split()[0]))
    for path in paths or doc_paths():
        with open(path, encoding="utf-8") as f:
            text = f.read()
        rel = os.path.relpath(path, ROOT)
        for span in code_spans(text):
            for cmd in re.split(r"\s*(?:\||&&|;|\$\(|\))\s*", span.split(" # ")[0]):
                cmd = cmd.strip()
                words = cmd.split()
                if not words:
                    continue
                m = re.search(r"(?:^|\s|/)(?:soccerbench|bootstrap\.sh)\s+([a-z]+)", cmd)
                if m and m.group(1) in per:
                    known, where = per[m.group(1)], "soccerbench " + m.group(1)
                    cmd = cmd[m.end():]
                elif FOREIGN.match(words[0]) or "soccerbench" in words[0]:
                    continue
                else:
                    known, where = every, "any soccerbench command"
                for opt in OPTION.findall(cmd):
                    if opt not in known and not FOREIGN_OPTION.match(opt):
                        missing.append("%s: `%s` shows %s, which %s does not have" %
                                       (rel, span.strip(), opt, where))
    for line in sorted(set(missing)):
        print(line)
    if missing:
        print("make_docs options: %d problem(s): options the docs show that --help lacks, or help that contradicts itself" %
              len(set(missing)))
        return 1
    print("make_docs options: every option the docs show is in its command's --help (%d "
          "commands)" % len(subs))
    return 0


def main(argv):
    if len(argv) < 3 or argv[1] not in ("update", "check", "selftest", "options"):
        sys.exit(__doc__)
    ctx = Context(argv[2])
    rest = argv[3:]
    if argv[1] == "update":
        everything = "--all" in rest
        names = rest[rest.index("--only") + 1:] if "--only" in rest else None
        update(ctx, names, everything)
        return 0
    return {"check": check, "selftest": selftest, "options": options}[argv[1]](ctx)


if __name__ == "__main__":
    sys.exit(main(sys.argv))
