"""Benchmarks - the report half of run_benchmarks.py: RESULTS.md tables and the ns/call bar chart.

Input is the `data` dict run_benchmarks.main() collects; nothing here runs a benchmark.
"""
import os

CONFIGS = {"native": "-O3 -march=native", "portable": "-O2"}
AREAS = ("kinematics", "dynamics")
VARIANTS = ("generated", "generated_float", "generated_param", "reference", "sympy", "ginac", "hand", "hand_float")
FUNCTIONS = ("leg_lengths", "leg_jacobian", "leg_rates", "forward_kinematics",
             "inverse_dynamics", "forward_dynamics", "mass_matrix")
PEER_FUNCTIONS = ("leg_lengths", "leg_jacobian", "leg_rates", "inverse_dynamics")
# What the SymPy and GiNaC generators write (their forward_kinematics is a fixed Newton loop around
# their leg_lengths and leg_jacobian), and the generation run that asks flightsim-codegen for the same.
PEER_GENERATED = PEER_FUNCTIONS + ("forward_kinematics",)
SAME_FUNCTIONS_RUN = "flightsim-codegen, the peers' functions"
# Hand-written sections of RESULTS.md: the script rewrites everything else and keeps what lies between
# `<!-- keep:NAME:begin -->` and `<!-- keep:NAME:end -->`, or writes the placeholder when there is none.
KEPT_SECTIONS = {
    "analysis": ("Why goals were missed", "_Placeholder: analysis of the missed goals (emitted code, callgrind "
                 "annotate), written after a run; details and generator proposals go to the lead._"),
    "batch": ("Batch evaluation (SIMD lanes and cores)", "_Placeholder: ns per state of benchmarks/"
              "batch_benchmark.cpp (scalar call, lanes, lanes x 2 cores), measured by hand._"),
    "workspace": ("Workspace scans (poses per second)", "_Placeholder: poses/s of benchmarks/"
                  "workspace_scan_benchmark.cpp (generated scan kernels against Limits), measured by hand._"),
    "lead-notes": ("What was tried and what it bought", "_Placeholder for the lead: generator changes tried for "
                   "speed, and what each bought (function, before → after ns/call and instructions/call)._"),
}
# Flops of Eigen's PartialPivLU<6x6> factorisation plus one solve, which the peers call but do not count
# (their op counts cover the CSE'd expressions only): LU sum_k (5-k) div + (5-k)^2 mul and sub; the two
# triangular solves 15 mul + 15 sub each and 6 div.
LU6_FLOPS = {"add": 55 + 30, "mul": 55 + 30, "div": 15 + 6}

# The goals (reported, never asserted): (function, versus, largest allowed generated/versus ratio).
# "hand" is the hand-written fixed-size Eigen peer (benchmarks/peers/hand), not the dynamic-size reference.
TIME_GOALS = (("inverse_dynamics", "sympy", 0.5), ("inverse_dynamics", "hand", 0.67),
              ("leg_lengths", "sympy", 0.8), ("leg_jacobian", "sympy", 0.7))
OPS_GOAL = 0.8
GENERATION_GOAL = 0.5


def ratio(a, b):
    return a / b if a is not None and b else None


def fmt_ratio(r, digits=2):
    return "–" if r is None else f"{r:.{digits}f}"


def fmt_ns(s):
    if s is None:
        return "–"
    digits = 0 if s["median"] >= 100 else 1
    return f"{s['median']:.{digits}f} ({s['min']:.{digits}f}–{s['max']:.{digits}f})"


def verdict(values, limit):
    known = [v for v in values if v is not None]
    if not known:
        return "not measured"
    return "**met**" if all(v <= limit for v in known) else "**missed**" if all(v > limit for v in known) else \
        "**mixed**"


def median(data, config, function, variant):
    s = data["timings"][config].get((function, variant))
    return s["median"] if s else None


def instructions(data, config, function, variant):
    counts = data["callgrind"][config]
    return counts.get((function, variant)) if isinstance(counts, dict) else None


# --- sections -------------------------------------------------------------------------------------------

def mhz(data):
    values = sorted({c.get("mhz_per_cpu") for c in data["contexts"].values()} - {None})
    return "/".join(str(v) for v in values) or "?"


def setup_section(data):
    m = data["machine"]
    lines = ["## Setup", "", "| | |", "|---|---|",
             f"| date | {m['date']} |", f"| commit | `{m['commit']}` (benchmarks built from the working tree) |",
             f"| CPU | {m['cpu']}, {m['cpus']} logical CPUs at {mhz(data)} MHz, SIMD: {m['simd']} (/proc/cpuinfo) |",
             f"| load average | {m['load'][0]:.1f} at start, {m['load_end'][0]:.1f} at end (shared machine) |",
             f"| compiler | {m['compiler']}, C++20, `-DNDEBUG` |"]
    lines += [f"| `{c}` flags | `{flags}` |" for c, flags in CONFIGS.items()]
    lines += [f"| kernel | Linux {m['kernel']} |",
              f"| Google Benchmark | {data['repetitions']} repetitions, random interleaving, min time "
              f"{data['min_time']} per repetition; CPU time per call |",
              "| inputs | 1024 seeded random states (seed 20240611) walked in order; every call through one "
              "`std::function` from a loop in another TU, result kept with `benchmark::DoNotOptimize` |",
              f"| callgrind | `valgrind --tool=callgrind` around {data['callgrind_calls']} calls of one kernel "
              "(benchmark_driver), instructions per call |", ""]
    return lines


def goal_section(data):
    lines = ["## Goals of the issue (reported, not asserted)", "",
             "Ratios are generated (gen_default, double) over the peer, medians of the same run; `hand` is the "
             "hand-written fixed-size Eigen peer.", "",
             "The goals are set on the native build (the issue's rule); the portable verdict is shown beside it.", "",
             "| goal | native time | portable time | native instr. | portable instr. | verdict (native time) | portable time |",
             "|---|---|---|---|---|---|---|"]
    for function, versus, limit in TIME_GOALS:
        t = [ratio(median(data, c, function, "generated"), median(data, c, function, versus)) for c in CONFIGS]
        i = [ratio(instructions(data, c, function, "generated"), instructions(data, c, function, versus))
             for c in CONFIGS]
        lines.append(f"| `{function}` ≤ {limit} × {versus} | " + " | ".join(fmt_ratio(x, 3) for x in t + i) +
                     f" | {verdict(t[:1], limit)} | {verdict(t[1:], limit).strip('*')} |")
    lines += ["", "| goal | measured | verdict |", "|---|---|---|"]
    uniform = data["ops"]["uniform"]
    reported = data["ops"]["reported"]
    for function in PEER_FUNCTIONS + ("total",):
        u = ratio(uniform_total(uniform, "generated", function), uniform_total(uniform, "sympy", function))
        r = ratio(reported_total(reported, "generated", function), reported_total(reported, "sympy", function))
        lines.append(f"| op count of `{function}` ≤ {OPS_GOAL} × SymPy's | {fmt_ratio(u)} same ruler; "
                     f"{fmt_ratio(r)} as each tool reports | {verdict([u], OPS_GOAL)} |")
    gen = data["generation"]
    wall = {name: gen.get(name, {}).get("wall", {}).get("median") for name in gen}
    same = ratio(wall.get(SAME_FUNCTIONS_RUN), wall.get("ginac"))
    whole = ratio(wall.get("flightsim-codegen"), wall.get("ginac"))
    # The verdict compares like with like: the same functions from the same parameter file.
    lines += [f"| generation wall time ≤ {GENERATION_GOAL} × GiNaC's | {fmt_ratio(same)} for the functions GiNaC "
              f"writes; {fmt_ratio(whole)} for the whole model (three headers) | "
              f"{verdict([same], GENERATION_GOAL)} |", ""]
    return lines


def timing_section(data):
    lines = ["## Time per call (ns): median (min–max) over the repetitions", ""]
    for config in CONFIGS:
        present = [v for v in VARIANTS if any((f, v) in data["timings"][config] for f in FUNCTIONS)]
        lines += [f"### {config} (`{CONFIGS[config]}`)", "", "| function | " + " | ".join(present) + " |",
                  "|---|" + "---|" * len(present)]
        for f in FUNCTIONS:
            lines.append(f"| `{f}` | " + " | ".join(fmt_ns(data["timings"][config].get((f, v))) for v in present) + " |")
        lines += ["", "| function | gen/sympy | gen/ginac | gen/hand | gen/reference | float: gen/hand | float/double "
                  "| param/default |", "|---|---|---|---|---|---|---|---|"]
        for f in FUNCTIONS:
            g = median(data, config, f, "generated")
            cells = [ratio(g, median(data, config, f, v)) for v in ("sympy", "ginac", "hand", "reference")]
            cells += [ratio(median(data, config, f, "generated_float"), median(data, config, f, "hand_float")),
                      ratio(median(data, config, f, "generated_float"), g),
                      ratio(median(data, config, f, "generated_param"), g)]
            lines.append(f"| `{f}` | " + " | ".join(fmt_ratio(c) for c in cells) + " |")
        lines.append("")
    return lines


def callgrind_section(data):
    lines = ["## Instructions per call (callgrind)", "",
             "Deterministic, so immune to the machine's load; includes the loop and `std::function` dispatch "
             "(`overhead/empty` row).", ""]
    for config in CONFIGS:
        counts = data["callgrind"][config]
        lines += [f"### {config}", ""]
        if not isinstance(counts, dict):
            lines += [f"Not available: {counts}.", ""]
            continue
        present = [v for v in VARIANTS if any((f, v) in counts for f in FUNCTIONS)]
        lines += ["| function | " + " | ".join(present) + " | gen/sympy | gen/ginac | gen/hand | gen/reference |",
                  "|---|" + "---|" * (len(present) + 4)]
        for f in FUNCTIONS:
            cells = [f"{counts[(f, v)]:.0f}" if (f, v) in counts else "–" for v in present]
            g = counts.get((f, "generated"))
            cells += [fmt_ratio(ratio(g, counts.get((f, v)))) for v in ("sympy", "ginac", "hand", "reference")]
            lines.append(f"| `{f}` | " + " | ".join(cells) + " |")
        overhead = counts.get(("overhead", "empty"))
        if overhead is not None:
            lines.append(f"| `overhead/empty` | {overhead:.0f} | " + " | ".join("" for _ in range(len(present) + 3)) +
                         " |")
        lines.append("")
    return lines


def uniform_total(uniform, generator, function):
    table = uniform.get(generator)
    if table is None:
        return None
    if function == "total":
        parts = [uniform_total(uniform, generator, f) for f in PEER_FUNCTIONS]
        return sum(parts) if None not in parts else None
    c = table.get(function)
    if c is None:
        return None
    return c["total"] + (sum(LU6_FLOPS.values()) if c["lu"] else 0)


def reported_total(reported, generator, function):
    table = reported.get(generator, {})
    if function == "total":
        parts = [table.get(f) for f in PEER_FUNCTIONS]
        return sum(parts) if None not in parts else None
    return table.get(function)


def ops_section(data):
    uniform, reported = data["ops"]["uniform"], data["ops"]["reported"]
    lines = ["## Operation counts", "",
             "*Same ruler*: one counter (run_benchmarks.py `uniform_op_counts`) over the emitted C++ of all three "
             "headers: each binary `+ - * /`, `sqrt`, `sin`/`cos` and other math call once; `x*x` and "
             "`pow(x, 2)` one mul, `pow(x, -1/2)` one sqrt and one div; literals free; unary minus listed (`neg`) "
             "but not totalled, since compilers fold it into the neighbouring add or mul. The peers' "
             "`inverse_dynamics` calls Eigen's `PartialPivLU`, which their text does not show: its "
             f"{sum(LU6_FLOPS.values())} flops (6×6 LU + one solve) are added (`+LU`); the generated solver's "
             "Householder solve is in its text. *Reported*: `flightsim-codegen --report`, SymPy's `count_ops` after "
             "`cse`, the GiNaC peer's count of its printed tree (different rules: e.g. `count_ops` counts `x**2` "
             "as one POW and `a - b` as one SUB; the GiNaC peer counts `x*y*z` as two muls).", "",
             "| function | generated | sympy | ginac | gen/sympy | generated (rep.) | sympy (rep.) | ginac (rep.) "
             "| gen/sympy (rep.) |", "|---|---|---|---|---|---|---|---|---|"]
    for f in PEER_FUNCTIONS + ("total",):
        u = [uniform_total(uniform, g, f) for g in ("generated", "sympy", "ginac")]
        r = [reported_total(reported, g, f) for g in ("generated", "sympy", "ginac")]
        lu = " +LU" if f in ("inverse_dynamics", "total") else ""
        cells = [str(u[0]) if u[0] is not None else "–"] + \
                [f"{x}{lu}" if x is not None else "–" for x in u[1:]] + [fmt_ratio(ratio(u[0], u[1]))] + \
                [str(x) if x is not None else "–" for x in r] + [fmt_ratio(ratio(r[0], r[1]))]
        lines.append(f"| `{f}` | " + " | ".join(cells) + " |")
    gen = uniform.get("generated", {})
    lines += ["", "Breakdown on the same ruler (add/sub, mul, div, sqrt, sin/cos, neg, other calls):", "",
              "| function | generator | add | mul | div | sqrt | trig | neg | call |", "|---|---|---|---|---|---|---|---|---|"]
    for f in PEER_FUNCTIONS:
        for g in ("generated", "sympy", "ginac"):
            c = uniform.get(g, {}).get(f)
            if c:
                lines.append(f"| `{f}` | {g} | " + " | ".join(str(c[k]) for k in
                                                              ("add", "mul", "div", "sqrt", "trig", "neg", "call")) + " |")
    others = [f for f in FUNCTIONS if f not in PEER_FUNCTIONS and f in gen]
    if others:
        lines += ["", "Generated only: " + ", ".join(f"`{f}` {gen[f]['total']}" for f in others) +
                  " (same ruler; forward_kinematics counted with its five calls of forward_kinematics_step)."]
    lines.append("")
    return lines


def generation_section(data):
    gen = data["generation"]
    files = data["ops"].get("codegen_files", {})
    what = {"flightsim-codegen": "the whole model: " + ", ".join(f"{os.path.basename(f)} ({n} functions)"
                                                               for f, n in files.items()),
            SAME_FUNCTIONS_RUN: "solver.hpp: " + ", ".join(PEER_GENERATED) + " (`--config default_params.json "
                                "--scalar double --functions`) and the solve_6x6 they call",
            "sympy": "leg_lengths, leg_jacobian, leg_rates, inverse_dynamics (+ FK wrapper)",
            "ginac": "leg_lengths, leg_jacobian, leg_rates, inverse_dynamics (+ FK wrapper)"}
    base = gen.get("ginac", {}).get("wall", {}).get("median")
    lines = ["## Generation cost (whole process)", "",
             "Wall and CPU (user + sys) time of one process writing into a fresh directory; rounds interleaved, "
             "generators under 1 s run 4× as often (their wall time is mostly the machine's scheduling noise).", "",
             "| generator | generates | output | runs | wall s: median (min–max) | CPU s (median) | wall / GiNaC's "
             "| CPU / GiNaC's |", "|---|---|---|---|---|---|---|---|"]
    cpu_base = gen.get("ginac", {}).get("cpu", {}).get("median")
    for name, s in gen.items():
        w = s["wall"]
        lines.append(f"| {name} | {what.get(name, '')} | {s['bytes'] / 1024:.0f} KiB | {w['n']} | {w['median']:.3f} ({w['min']:.3f}–{w['max']:.3f}) "
                     f"| {s['cpu']['median']:.3f} | {fmt_ratio(ratio(w['median'], base))} "
                     f"| {fmt_ratio(ratio(s['cpu']['median'], cpu_base))} |")
    lines.append("")
    return lines


def check_section(data):
    lines = ["## Correctness of what was timed", "",
             "`benchmark_driver --check` runs every kernel at all 1024 states against the reference "
             "(relative max error per result block; forward kinematics: absolute pose error).", ""]
    for config in CONFIGS:
        c = data["checks"][config]
        fk = [l for l in c["lines"] if l.startswith("fk ")]
        worst = [l for l in c["lines"] if l.startswith("check ")]
        bad = [l for l in worst if not l.endswith(" ok")]
        lines.append(f"- {config}: {len(worst)} kernels checked, " +
                     ("all agree." if c["ok"] and not bad else f"MISMATCHES: {'; '.join(bad)}."))
        lines += [f"  - `{l[3:]}`" for l in fk]
    lines.append("")
    return lines


def kept_sections(path):
    """{name: text} of the hand-written sections of an existing RESULTS.md (placeholders otherwise)."""
    text = ""
    if os.path.exists(path):
        with open(path) as f:
            text = f.read()
    kept = {}
    for name, (_, placeholder) in KEPT_SECTIONS.items():
        begin, end = f"<!-- keep:{name}:begin -->", f"<!-- keep:{name}:end -->"
        kept[name] = text.split(begin, 1)[1].split(end, 1)[0].strip("\n") if begin in text and end in text \
            else placeholder
    return kept


def kept_section(name, kept):
    """The lines of hand-written section `name`: its title and its kept text between the markers."""
    title, _ = KEPT_SECTIONS[name]
    return [f"## {title}", "", f"<!-- keep:{name}:begin -->", kept[name], f"<!-- keep:{name}:end -->", ""]


def write_results(data, path):
    kept = kept_sections(path)
    lines = ["# Benchmark results", "",
             "Written by `benchmarks/run_benchmarks.py`. Do not edit by hand, except between `keep:` markers: "
             "the script rewrites everything else and keeps those sections. Chart: `results/ns_per_call.png`. "
             "The machine is shared and oversubscribed: read the medians and the callgrind counts, not single "
             "runs.", ""]
    lines += setup_section(data) + goal_section(data)
    lines += kept_section("analysis", kept)
    lines += timing_section(data)
    lines += kept_section("batch", kept) + kept_section("workspace", kept)
    lines += callgrind_section(data) + ops_section(data) + generation_section(data)
    lines += check_section(data)
    lines += kept_section("lead-notes", kept)
    with open(path, "w") as f:
        f.write("\n".join(lines))


def write_plot(data, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(len(CONFIGS), 1, figsize=(12, 4.5 * len(CONFIGS)), squeeze=False)
    colours = dict(zip(VARIANTS, ("#1f77b4", "#aec7e8", "#2ca02c", "#7f7f7f", "#d62728", "#ff7f0e", "#9467bd",
                                  "#c5b0d5")))
    for ax, config in zip(axes[:, 0], CONFIGS):
        timings = data["timings"][config]
        present = [v for v in VARIANTS if any((f, v) in timings for f in FUNCTIONS)]
        width = 0.8 / len(present)
        for j, v in enumerate(present):
            xs, ys, lo, hi = [], [], [], []
            for i, f in enumerate(FUNCTIONS):
                s = timings.get((f, v))
                if s:
                    xs.append(i + (j - (len(present) - 1) / 2) * width)
                    ys.append(s["median"])
                    lo.append(s["median"] - s["min"])
                    hi.append(s["max"] - s["median"])
            ax.bar(xs, ys, width, yerr=[lo, hi], capsize=2, label=v, color=colours[v])
        ax.set_yscale("log")
        ax.set_xticks(range(len(FUNCTIONS)))
        ax.set_xticklabels(FUNCTIONS)
        ax.set_ylabel("ns per call (median, min–max)")
        ax.set_title(f"{config}: {CONFIGS[config]}  —  {data['machine']['cpu']}, {data['machine']['compiler']}")
        ax.grid(axis="y", which="both", alpha=0.3)
        ax.set_ylim(top=ax.get_ylim()[1] * 8)  # head room for the legend
        ax.legend(ncol=len(present), fontsize=8, loc="upper left")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
