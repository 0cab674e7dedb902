#!/usr/bin/env python3
"""Firmware - executed instructions per call of every float solver function on an emulated Cortex-M4F.

Runs the probe image (m4_probe.cpp + m4_startup.cpp + the solver object, linked with mps2_an386.ld) on
QEMU's mps2-an386 board with TCG's execution trace in one-instruction-per-block mode:
  -singlestep      every translation block holds exactly one guest instruction;
  -d exec,nochain  every executed block is logged ("Trace ..." line with its guest PC), because
                   block chaining, which would skip the log, is off.
So the trace has one line per executed instruction. No -icount: its I/O re-translation would log a
rewound block twice. A call's count runs from the function's first instruction up to the return into
the probe (the code between probe_start and probe_end), so it includes the function's callees (the
generated callees and newlib's sinf, cosf, sqrtf) and nothing of the probe's own argument set-up;
the instructions outside the solver's own functions are counted apart (the libraries' share).

The probe prints every result bit-exactly; the same program built for the host prints its results too,
and the emulated leg lengths and inverse-dynamics efforts must agree with the host's within float
tolerances (below). Writes `<function> <mean> <min> <max> <mean in the libraries>` lines to --out;
exit 1 on any failure.
"""
import argparse
import bisect
import os
import re
import struct
import subprocess
import sys

# The crosscheck tests bound each float solver's error against the double reference by 1e-5 (leg
# lengths) and 1e-4 (leg forces, ring torques) of each block's largest magnitude; two float solvers
# (M4 and host, with different libm and contraction) then differ by at most twice that.
TOLERANCES = {"leg_lengths": 2e-5, "inverse_dynamics": 2e-4, "inverse_dynamics_torques": 2e-4}
TRACE_PC = re.compile(rb"^Trace \d+: \S+ \[[0-9a-f]+/([0-9a-f]+)/")
FUNCTION_NAME = re.compile(r"flightsim::gen_default::(\w+)<float>\(")
# The inline sin_cos kernel, sin_cos_each and their helpers: part of the solver's code, but not called
# by the probe.
KERNEL_NAME = re.compile(r"flightsim::gen_default::sin_cos(_each|_detail::\w+)?<")


class Image:
    """The symbols of the probe image that the count needs."""

    def __init__(self, nm, elf):
        text = subprocess.run([nm, "-S", "-C", "--defined-only", elf], check=True, capture_output=True,
                              text=True).stdout
        self.entries = {}  # entry address -> generated function name
        marks, ranges = {}, []
        for line in text.splitlines():
            fields = line.split(" ", 3)
            if len(fields) == 3:  # no size: the linker script's marks
                address, _, name = fields
                if name in ("probe_start", "probe_end"):
                    marks[name] = int(address, 16)
                continue
            address, size, _, name = fields
            address = int(address, 16) & ~1  # Thumb bit
            match = FUNCTION_NAME.search(name)
            if KERNEL_NAME.search(name):
                ranges.append((address, address + int(size, 16)))
            elif match:
                self.entries[address] = match.group(1)
                ranges.append((address, address + int(size, 16)))
        if len(marks) != 2 or not self.entries:
            sys.exit(f"m4_instruction_counts: {elf} lacks probe_start/probe_end or the solver's functions")
        self.probe = (marks["probe_start"], marks["probe_end"])
        ranges.sort()
        self.starts = [r[0] for r in ranges]
        self.ends = [r[1] for r in ranges]

    def in_solver(self, pc):
        """True if pc lies in a generated function (else in newlib's libm, libc or libgcc)."""
        i = bisect.bisect_right(self.starts, pc) - 1
        return i >= 0 and pc < self.ends[i]


def run_qemu(qemu, elf, output, trace):
    command = [qemu, "-M", "mps2-an386", "-display", "none", "-monitor", "none", "-serial", "none",
               "-chardev", f"file,id=semihosting,path={output}",
               "-semihosting-config", "enable=on,target=native,chardev=semihosting",
               "-singlestep", "-d", "exec,nochain", "-D", trace, "-kernel", elf]
    result = subprocess.run(command, stdin=subprocess.DEVNULL, capture_output=True, text=True, timeout=300)
    if result.returncode != 0:
        sys.exit(f"m4_instruction_counts: the probe failed on QEMU (exit {result.returncode}):\n{result.stderr}")


def count_calls(trace, image):
    """{function: [(instructions, of which in the libraries) of each call made by the probe]}."""
    counts = {}
    inside, executed, library = None, 0, 0
    with open(trace, "rb") as lines:
        for line in lines:
            match = TRACE_PC.match(line)
            if not match:
                continue
            pc = int(match.group(1), 16)
            if inside is None:
                if pc in image.entries:
                    inside, executed, library = image.entries[pc], 1, 0
            elif image.probe[0] <= pc < image.probe[1]:
                counts.setdefault(inside, []).append((executed, library))
                inside = None
            else:
                executed += 1
                library += 0 if image.in_solver(pc) else 1
    return counts


def results(path):
    """{(function, state): [floats]} from a probe's output."""
    table = {}
    with open(path, encoding="ascii") as lines:
        for line in lines:
            function, state, *words = line.split()
            table[(function, int(state, 16))] = [struct.unpack(">f", bytes.fromhex(w))[0] for w in words]
    return table


def compare(emulated, host):
    """Problems found comparing the M4's results with the host's; prints the worst differences."""
    problems = []
    if set(emulated) != set(host):
        problems.append(f"the M4 printed {len(emulated)} results, the host {len(host)}")
    for function, tolerance in TOLERANCES.items():
        worst = 0.0
        keys = sorted(k for k in host if k[0] == function)
        if not keys:
            problems.append(f"no {function} results to compare")
        for key in keys:
            m4, ref = emulated.get(key, []), host[key]
            scale = max(abs(v) for v in ref)
            if len(m4) != len(ref) or scale == 0:
                problems.append(f"{function} state {key[1]}: {len(m4)} values on the M4, {len(ref)} on the host")
                continue
            error = max(abs(a - b) for a, b in zip(m4, ref)) / scale
            worst = max(worst, error)
            if not error <= tolerance:
                problems.append(f"{function} state {key[1]}: M4 {m4} vs host {ref} (relative {error:.2e})")
        print(f"M4 vs host {function}: largest relative difference {worst:.2e} (tolerance {tolerance:.0e}, "
              f"{len(keys)} states)")
    return problems


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    for name in ("qemu", "nm", "elf", "host-output", "work", "out"):
        parser.add_argument("--" + name, required=True)
    args = parser.parse_args()

    image = Image(args.nm, args.elf)
    output, trace = f"{args.work}/m4_output.txt", f"{args.work}/m4_trace.log"
    run_qemu(args.qemu, args.elf, output, trace)
    emulated, host = results(output), results(args.host_output)
    problems = compare(emulated, host)

    counts = count_calls(trace, image)
    os.remove(trace)  # tens of MB; rerun to see it again
    states = len({state for _, state in host})
    for function in sorted(set(image.entries.values())):
        calls = counts.get(function, [])
        if len(calls) != states:
            problems.append(f"{function}: {len(calls)} calls traced, {states} expected")
    # Branch-free and free of libm calls: solve_6x6 must take exactly the same path every time, which
    # also shows that the trace counts reproducibly.
    solve = {c[0] for c in counts.get("solve_6x6", [])}
    if len(solve) > 1:
        problems.append(f"solve_6x6 executed {sorted(solve)} instructions in different calls")
    with open(args.out, "w", encoding="ascii") as out:
        for function in sorted(counts):
            total = [c[0] for c in counts[function]]
            library = [c[1] for c in counts[function]]
            mean = round(sum(total) / len(total))
            out.write(f"{function} {mean} {min(total)} {max(total)} {round(sum(library) / len(library))}\n")
            print(f"{function}: {mean} ({min(total)}-{max(total)}) instructions per call, "
                  f"{round(sum(library) / len(library))} of them in the libraries ({len(total)} calls)")
    if problems:
        print("m4_instruction_counts: FAILED\n  " + "\n  ".join(problems))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
