#!/usr/bin/python3
"""Benchmarks - builds both benchmark configurations, runs them, and writes benchmarks/RESULTS.md and
benchmarks/results/ns_per_call.png (timings, ratios, callgrind instructions, op counts, generation cost).

Usage: benchmarks/run_benchmarks.py [--build-dir DIR] [--repetitions N] [--generation-runs N] [--quick]
Needs: cmake, a C++ compiler, Google Benchmark, valgrind, /usr/bin/python3 with matplotlib.
"""
import argparse
import datetime
import json
import os
import pickle
import platform
import re
import resource
import statistics
import subprocess
import sys
import tempfile
import time

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
HERE = os.path.join(REPO, "benchmarks")
sys.path.insert(0, HERE)
sys.dont_write_bytecode = True  # no __pycache__ in the source tree
from run_benchmarks_report import (AREAS, CONFIGS, PEER_GENERATED, SAME_FUNCTIONS_RUN, write_plot,  # noqa: E402
                                   write_results)


def log(message):
    print(f"[run_benchmarks] {message}", file=sys.stderr, flush=True)


def run(cmd, **kwargs):
    log(" ".join(cmd))
    return subprocess.run(cmd, check=True, text=True, **kwargs)


# --- build ------------------------------------------------------------------------------------------

def build(build_dir, jobs):
    run(["cmake", "-S", REPO, "-B", build_dir, "-DCMAKE_BUILD_TYPE=Release", "-DFLIGHTSIM_BUILD_BENCHMARKS=ON",
         "-DFLIGHTSIM_BENCHMARK_CONFIGS=" + ";".join(CONFIGS)], stdout=subprocess.DEVNULL)
    targets = [f"benchmarks_{c}" for c in CONFIGS] + ["flightsim-codegen"]
    if os.path.exists(os.path.join(REPO, "benchmarks/peers/ginac/CMakeLists.txt")):
        targets.append("generate_ginac_solver")
    run(["cmake", "--build", build_dir, "-j", str(jobs), "--target", *targets], stdout=subprocess.DEVNULL)


# --- Google Benchmark timings -----------------------------------------------------------------------

def run_google_benchmarks(build_dir, out_dir, repetitions, min_time):
    """{config: {(function, variant): [ns per call of each repetition]}} from the JSON of every binary."""
    timings, contexts = {}, {}
    for config in CONFIGS:
        timings[config] = {}
        for area in AREAS:
            binary = os.path.join(build_dir, "bin", f"{area}_benchmark_{config}")
            cmd = [binary, f"--benchmark_repetitions={repetitions}", "--benchmark_enable_random_interleaving=true",
                   "--benchmark_report_aggregates_only=false", "--benchmark_format=json"]
            if min_time:
                cmd.append(f"--benchmark_min_time={min_time}")
            result = run(cmd, stdout=subprocess.PIPE)
            with open(os.path.join(out_dir, f"{area}_{config}.json"), "w") as f:
                f.write(result.stdout)
            data = json.loads(result.stdout)
            contexts[config] = data["context"]
            for b in data["benchmarks"]:
                if b.get("run_type") != "iteration":
                    continue
                assert b["time_unit"] == "ns", b["time_unit"]
                function, variant = b["run_name"].split("/", 1)
                # CPU time: on a shared, oversubscribed machine it leaves out the time we were descheduled.
                timings[config].setdefault((function, variant), []).append(b["cpu_time"])
    return timings, contexts


def summarize(samples):
    return {"median": statistics.median(samples), "min": min(samples), "max": max(samples), "n": len(samples)}


# --- callgrind ----------------------------------------------------------------------------------------

def callgrind_counts(build_dir, out_dir, calls):
    """{config: {(function, variant): instructions per call}} or {config: "why not"}."""
    counts = {}
    for config in CONFIGS:
        driver = os.path.join(build_dir, "bin", f"benchmark_driver_{config}")
        names = run([driver, "--list"], stdout=subprocess.PIPE).stdout.split()
        counts[config] = {}
        for name in names:
            out_file = os.path.join(out_dir, f"callgrind.{config}.{name.replace('/', '.')}")
            cmd = ["valgrind", "--tool=callgrind", f"--callgrind-out-file={out_file}", "--collect-atstart=no",
                   "--toggle-collect=flightsim_bench_measured_calls", driver, "--kernel", name, "--calls", str(calls)]
            proc = subprocess.run(cmd, text=True, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
            if proc.returncode != 0:
                lines = [l for l in proc.stderr.splitlines() if "unhandled instruction" in l or "Illegal" in l]
                counts[config] = "valgrind failed on this build (" + (lines[0].strip("= ") if lines else
                                                                       f"exit {proc.returncode}") + ")"
                log(f"callgrind {config}: {counts[config]}")
                break
            with open(out_file) as f:
                total = next(int(l.split()[1]) for l in f if l.startswith("totals:") or l.startswith("summary:"))
            function, variant = name.split("/", 1)
            counts[config][(function, variant)] = total / calls
    return counts


def driver_checks(build_dir):
    """The driver's --check output per configuration (agreement with the reference, FK statistics)."""
    checks = {}
    for config in CONFIGS:
        driver = os.path.join(build_dir, "bin", f"benchmark_driver_{config}")
        proc = subprocess.run([driver, "--check"], text=True, stdout=subprocess.PIPE)
        checks[config] = {"ok": proc.returncode == 0, "lines": proc.stdout.splitlines()}
    return checks


# --- operation counts ---------------------------------------------------------------------------------

MATH_CALLS = {"sin", "cos", "tan", "sqrt", "pow", "exp", "log", "copysign", "abs", "fabs", "atan2"}
TOKEN = re.compile(r"\s*(?:(?P<num>(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)|(?P<id>[A-Za-z_][\w:]*)|(?P<op>.))")


def function_bodies(text):
    """{name: body text} of every top-level `inline ... name(...) {` ... `}` in a header."""
    bodies, name, lines = {}, None, []
    for line in text.splitlines():
        m = re.match(r"inline\s.*?\b(\w+)\(", line)
        if name is None and m:
            name, lines = m.group(1), []
        elif name is not None and line == "}":
            bodies[name] = "\n".join(lines)
            name = None
        elif name is not None:
            lines.append(line)
    return bodies


def without_sin_cos_kernel(text):
    """The header without the inline sin_cos kernel (templates/sin_cos.h.tmpl): on this ruler a call
    `sin_cos(x)` counts as the sin and the cos it returns, as std::sin and std::cos count, so the three
    generators stay comparable; the kernel's own arithmetic is in its ulp test and the time tables."""
    text = re.sub(r"namespace sin_cos_detail \{.*?\}  // namespace sin_cos_detail\n", "", text, flags=re.S)
    return re.sub(r"template <typename T>\ninline SinCos<T> sin_cos\(const T& x\) noexcept \{.*?\n\}\n", "",
                  text, flags=re.S)


def count_statement(expr, counts):
    """Adds the operations of one right-hand side, every operation counted once as written."""
    tokens = [(k, v) for m in TOKEN.finditer(expr) for k, v in m.groupdict().items() if v is not None]
    prev = None
    i = 0
    while i < len(tokens):
        kind, value = tokens[i]
        if kind == "id" and i + 1 < len(tokens) and tokens[i + 1][1] == "(":
            base = value.split("::")[-1]
            if base == "pow":
                depth, j = 0, i + 1
                while True:
                    depth += {"(": 1, ")": -1}.get(tokens[j][1], 0)
                    if depth == 1 and tokens[j][1] == ",":
                        comma = j
                    if depth == 0:
                        break
                    j += 1
                exponent = "".join(v for _, v in tokens[comma + 1:j])
                count_statement("".join(v + " " for _, v in tokens[i + 2:comma]), counts)
                if exponent in ("2", "2.0"):
                    counts["mul"] += 1
                elif exponent in ("3", "3.0"):
                    counts["mul"] += 2
                elif exponent in ("1.0/2.0", "(1.0/2.0)", "0.5"):
                    counts["sqrt"] += 1
                elif exponent in ("-1.0/2.0", "-(1.0/2.0)", "-0.5"):
                    counts["sqrt"] += 1
                    counts["div"] += 1
                elif exponent in ("-1", "-1.0"):
                    counts["div"] += 1
                else:
                    counts["call"] += 1
                prev, i = ("id", ")"), j + 1
                continue
            if base == "sin_cos":
                counts["trig"] += 2
            elif base in MATH_CALLS:
                counts["trig" if base in ("sin", "cos", "tan") else "sqrt" if base == "sqrt" else "call"] += 1
        if kind == "op" and value in "+-*/":
            binary = prev is not None and (prev[0] in ("num", "id") or prev[1] == ")")
            if binary:
                counts["add" if value in "+-" else "mul" if value == "*" else "div"] += 1
            elif value == "-" and i + 1 < len(tokens) and tokens[i + 1][0] != "num":
                counts["neg"] += 1  # a negated literal is a constant, not an operation
        prev = (kind, value)
        i += 1


def uniform_op_counts(header_path):
    """{function: {add, mul, div, sqrt, trig, neg, call, total, lu}} of a generated or peer header: one
    ruler for all three generators (x*x, pow(x, 2) = 1 mul; pow(x, 1/2) = sqrt; pow(x, -1/2) = sqrt + div;
    T(c), literals, element reads and writes free; unary minus counted apart). `lu` marks bodies that call
    Eigen's PartialPivLU."""
    with open(header_path) as f:
        bodies = function_bodies(without_sin_cos_kernel(f.read()))
    own, callees = {}, {}
    for name, body in bodies.items():
        counts = dict.fromkeys(("add", "mul", "div", "sqrt", "trig", "neg", "call"), 0)
        for statement in body.split(";"):
            if "=" not in statement:
                continue
            lhs, rhs = statement.split("=", 1)
            if lhs.rstrip().endswith(("-", "+")):  # `x -= y`: one more operation
                counts["add"] += 1
            count_statement(re.sub(r"\bT\(([^()]*)\)", r"\1", rhs), counts)
        own[name] = counts
        # Calls of other functions of the same header (forward_kinematics -> forward_kinematics_step):
        # their operations count once per call, as flightsim-codegen --report counts them.
        callees[name] = [c for c in re.findall(r"\b(\w+)\(", body) if c in bodies and c != name]
    result = {}

    def with_callees(name):
        if name not in result:
            counts = dict(own[name])
            for callee in callees[name]:
                for key, value in with_callees(callee).items():
                    if key not in ("total", "lu"):
                        counts[key] += value
            # Unary minus is shown but not totalled: compilers fold it into the neighbouring add or mul
            # (b + -a is b - a exactly), and the printers differ most in where they write it.
            counts["total"] = sum(v for k, v in counts.items() if k != "neg")
            counts["lu"] = "PartialPivLU" in bodies[name]
            result[name] = counts
        return result[name]

    for name in bodies:
        with_callees(name)
    return result


def codegen_report(build_dir):
    """[(file, function, total)] of `flightsim-codegen --report` (every committed header)."""
    out = run([os.path.join(build_dir, "bin", "flightsim-codegen"), "--report"], stdout=subprocess.PIPE).stdout
    return [(c[0], c[1], int(c[8])) for c in (line.split() for line in out.splitlines()[1:]) if len(c) == 9]


def peer_reported_ops(build_dir):
    """{peer: {function: total}} from the peers' *_ops.json."""
    found = {}
    for peer in ("sympy", "ginac"):
        path = os.path.join(build_dir, "peers", peer, f"{peer}_ops.json")
        if os.path.exists(path):
            with open(path) as f:
                found[peer] = {k: v["total"] for k, v in json.load(f)["functions"].items()}
    return found


def op_counts(build_dir):
    headers = {"generated": os.path.join(build_dir, "generated/flightsim/default_solver.hpp"),
               "sympy": os.path.join(build_dir, "peers/sympy/sympy_solver.hpp"),
               "ginac": os.path.join(build_dir, "peers/ginac/ginac_solver.hpp")}
    uniform = {k: uniform_op_counts(p) for k, p in headers.items() if os.path.exists(p)}
    reported = peer_reported_ops(build_dir)
    rows = codegen_report(build_dir)
    reported["generated"] = {f: total for file, f, total in rows if file == "flightsim/default_solver.hpp"}
    files = {}
    for file, _, _ in rows:
        files[file] = files.get(file, 0) + 1
    return {"uniform": uniform, "reported": reported, "codegen_files": files}


# --- generation cost ----------------------------------------------------------------------------------

def generation_commands(build_dir, out):
    params = os.path.join(REPO, "params/default_params.json")
    params_args = ["--params", params] if os.path.exists(params) else []
    codegen = os.path.join(build_dir, "bin", "flightsim-codegen")
    commands = {"flightsim-codegen": [codegen, "--out", out],
                # Like for like: the functions the peers generate, for the same parameter file.
                SAME_FUNCTIONS_RUN: [codegen, "--config", params, "--scalar", "double",
                                     "--functions", ",".join(PEER_GENERATED), "--out", out]}
    sympy_script = os.path.join(HERE, "peers/sympy/generate_sympy_solver.py")
    if os.path.exists(sympy_script):
        commands["sympy"] = ["/usr/bin/python3", sympy_script, "--out", out, *params_args]
    ginac = os.path.join(build_dir, "peers/ginac/generate_ginac_solver")
    if os.path.exists(ginac):
        commands["ginac"] = [ginac, "--out", out, *params_args]
    return commands


def generation_cost(build_dir, runs):
    """{generator: {wall: summary, cpu: summary}}: whole-process times into a fresh directory, rounds
    interleaved. Generators under a second get 4x the rounds: their wall time is mostly scheduling noise
    on a loaded machine, which more samples tame at no real cost."""
    samples = {}
    names = list(generation_commands(build_dir, "unused"))
    for r in range(4 * runs):
        for name in names:
            if r >= runs and statistics.median(samples[name]["wall"]) > 1.0:
                continue
            with tempfile.TemporaryDirectory() as out:
                cmd = generation_commands(build_dir, out)[name]
                before = resource.getrusage(resource.RUSAGE_CHILDREN)
                start = time.perf_counter()
                subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
                wall = time.perf_counter() - start
                after = resource.getrusage(resource.RUSAGE_CHILDREN)
                cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
                samples.setdefault(name, {"wall": [], "cpu": [], "bytes": output_bytes(out)})
                samples[name]["wall"].append(wall)
                samples[name]["cpu"].append(cpu)
                log(f"generation round {r + 1} {name}: {wall:.2f} s wall, {cpu:.2f} s CPU")
    return {k: {"wall": summarize(v["wall"]), "cpu": summarize(v["cpu"]), "bytes": v["bytes"]}
            for k, v in samples.items()}


def output_bytes(directory):
    """Total size of the generated headers (*.hpp) under `directory`."""
    return sum(os.path.getsize(os.path.join(root, f)) for root, _, files in os.walk(directory)
               for f in files if f.endswith(".hpp"))


# --- machine --------------------------------------------------------------------------------------------

def machine_info(build_dir):
    model, flags = "unknown", set()
    with open("/proc/cpuinfo") as f:
        for line in f:
            if line.startswith("model name") and model == "unknown":
                model = line.split(":", 1)[1].strip()
            if line.startswith("flags") and not flags:
                flags = set(line.split(":", 1)[1].split())
    compiler = "c++"
    with open(os.path.join(build_dir, "CMakeCache.txt")) as f:
        for line in f:
            if line.startswith("CMAKE_CXX_COMPILER:"):
                compiler = line.split("=", 1)[1].strip()
    version = subprocess.run([compiler, "--version"], text=True, stdout=subprocess.PIPE).stdout.splitlines()[0]
    commit = subprocess.run(["git", "-C", REPO, "rev-parse", "--short", "HEAD"], text=True,
                            stdout=subprocess.PIPE).stdout.strip()
    simd = [x for x in ("sse4_2", "avx2", "fma", "avx512f") if x in flags]
    return {"cpu": model, "cpus": os.cpu_count(), "simd": " ".join(simd), "compiler": version,
            "kernel": platform.release(), "commit": commit, "load": os.getloadavg(),
            "date": datetime.datetime.now().astimezone().strftime("%Y-%m-%d %H:%M %Z")}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build-dir", default=os.path.join(REPO, "build-bench"))
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--repetitions", type=int, default=10)
    parser.add_argument("--min-time", default="", help="--benchmark_min_time in seconds (default: the library's)")
    parser.add_argument("--generation-runs", type=int, default=5)
    parser.add_argument("--callgrind-calls", type=int, default=1000)
    parser.add_argument("--quick", action="store_true", help="2 repetitions, 0.01 s, 1 generation run (trial runs)")
    parser.add_argument("--skip-build", action="store_true")
    parser.add_argument("--results", default=os.path.join(HERE, "RESULTS.md"))
    parser.add_argument("--report-only", action="store_true",
                        help="rewrite RESULTS.md from the last run's saved data, recounting operations only")
    args = parser.parse_args()
    if args.quick:
        args.repetitions, args.min_time, args.generation_runs, args.callgrind_calls = 2, "0.01", 1, 50

    build_dir = os.path.abspath(args.build_dir)
    raw_dir = os.path.join(build_dir, "benchmark-results")
    os.makedirs(raw_dir, exist_ok=True)
    saved = os.path.join(raw_dir, "data.pickle")  # pickle: the timing tables are keyed by tuples
    if args.report_only:
        with open(saved, "rb") as f:
            data = pickle.load(f)
        data["ops"] = op_counts(build_dir)
        write_results(data, args.results)
        log(f"wrote {args.results} from {saved}")
        return
    if not args.skip_build:
        build(build_dir, args.jobs)
    machine = machine_info(build_dir)
    data = {"machine": machine, "configs": CONFIGS, "repetitions": args.repetitions,
            "min_time": args.min_time or "library default (0.5 s)", "callgrind_calls": args.callgrind_calls}
    data["checks"] = driver_checks(build_dir)
    timings, data["contexts"] = run_google_benchmarks(build_dir, raw_dir, args.repetitions, args.min_time)
    data["timings"] = {c: {k: summarize(v) for k, v in t.items()} for c, t in timings.items()}
    data["callgrind"] = callgrind_counts(build_dir, raw_dir, args.callgrind_calls)
    data["ops"] = op_counts(build_dir)
    data["generation"] = generation_cost(build_dir, args.generation_runs)
    data["machine"]["load_end"] = os.getloadavg()
    with open(saved, "wb") as f:
        pickle.dump(data, f)

    os.makedirs(os.path.join(HERE, "results"), exist_ok=True)
    write_plot(data, os.path.join(HERE, "results", "ns_per_call.png"))
    write_results(data, args.results)
    log(f"wrote {args.results} and benchmarks/results/ns_per_call.png (raw data in {raw_dir})")


if __name__ == "__main__":
    main()
