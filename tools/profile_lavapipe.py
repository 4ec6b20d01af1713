#!/usr/bin/env python3
"""Where lavapipe spends a GPU-backend run's time, instruction by instruction.

llvmpipe compiles each kernel to machine code at run time, in memory no file names, so perf samples it
but can neither name nor show it. This runs the command under perf (clock: CLOCK_MONOTONIC) and, while
it runs, copies every executable anonymous mapping of it from /proc/PID/mem whenever its bytes change;
afterwards each sample is matched to the copy of its mapping taken last before it, the copies are
disassembled with objdump, and the hottest 128-byte blocks are printed with each instruction's share of
all samples. The same run is sampled and read, so no address has to match between two runs.

Not part of the build or the tests: a developer's tool for the kernels' speed. Needs perf (and a
perf_event_paranoid that lets it sample), objdump, and leave to read the command's memory, which an
ancestor has under Linux's default ptrace_scope of 1.

usage: tools/profile_lavapipe.py [--blocks N] OUT_DIR COMMAND [ARGS...]
  e.g. tools/profile_lavapipe.py /tmp/prof build/host/hollow render scenes/sponza/sponza.json \\
         --backend gpu --res 256x256 --spp 8 --quiet --out /tmp/prof.exr
"""
import argparse
import bisect
import collections
import os
import re
import shutil
import subprocess
import sys
import time

SNAPSHOT_EVERY_S = 0.25


def command_pid(perf):
    """The command perf forked, once it exists."""
    while perf.poll() is None:
        try:
            with open(f"/proc/{perf.pid}/task/{perf.pid}/children") as f:
                children = f.read().split()
            if children:
                return int(children[0])
        except OSError:
            pass
        time.sleep(0.01)
    return None


def executable_anonymous_mappings(pid):
    with open(f"/proc/{pid}/maps") as f:
        for line in f:
            fields = line.split()
            if "x" in fields[1] and len(fields) == 5:  # no path: not a file, so compiled at run time
                lo, hi = (int(x, 16) for x in fields[0].split("-"))
                yield lo, hi


def snapshot_while_running(perf, pid, out_dir):
    """(time, start, path) of every copy taken, a copy per mapping whenever its bytes changed."""
    copies, last = [], {}
    while perf.poll() is None:
        now = time.clock_gettime(time.CLOCK_MONOTONIC)
        try:
            mappings = list(executable_anonymous_mappings(pid))
            with open(f"/proc/{pid}/mem", "rb") as mem:
                for lo, hi in mappings:
                    mem.seek(lo)
                    code = mem.read(hi - lo)
                    if last.get(lo) != code:
                        last[lo] = code
                        path = os.path.join(out_dir, f"code_{lo:x}_{len(copies)}.bin")
                        with open(path, "wb") as f:
                            f.write(code)
                        copies.append((now, lo, hi, path))
        except OSError:
            pass  # the command ended between the reads
        time.sleep(SNAPSHOT_EVERY_S)
    return copies


def samples(out_dir):
    """(time, address) of every sample."""
    script = subprocess.run(["perf", "script", "-i", os.path.join(out_dir, "perf.data"), "-F", "time,ip"],
                            capture_output=True, text=True, check=True).stdout
    for line in script.splitlines():
        fields = line.split()
        if len(fields) == 2:
            yield float(fields[0].rstrip(":")), int(fields[1], 16)


def copy_of(copies_by_start, starts, t, ip):
    """The copy of ip's mapping taken last before time t (else the first one taken)."""
    i = bisect.bisect_right(starts, ip) - 1
    if i < 0:
        return None
    taken = copies_by_start[starts[i]]
    if ip >= taken[0][2]:
        return None
    before = [c for c in taken if c[0] <= t]
    return before[-1] if before else taken[0]


def disassemble(copy):
    _, lo, _, path = copy
    text = subprocess.run(["objdump", "-D", "-b", "binary", "-m", "i386:x86-64", f"--adjust-vma={lo:#x}", path],
                          capture_output=True, text=True, check=True).stdout
    code = {}
    for line in text.splitlines():
        m = re.match(r"\s*([0-9a-f]+):\s+(?:[0-9a-f]{2} )+\s*(.*)", line)
        if m:
            code[int(m.group(1), 16)] = m.group(2).strip()
    return code


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--blocks", type=int, default=12, help="how many 128-byte blocks to print")
    parser.add_argument("out_dir")
    parser.add_argument("command", nargs=argparse.REMAINDER)
    args = parser.parse_args()
    if not args.command:
        parser.error("no command to profile")
    for tool in ("perf", "objdump"):
        if not shutil.which(tool):
            sys.exit(f"profile_lavapipe: {tool} is not installed")
    os.makedirs(args.out_dir, exist_ok=True)
    with open(os.path.join(args.out_dir, "command.log"), "w") as log:
        perf = subprocess.Popen(["perf", "record", "-q", "-k", "CLOCK_MONOTONIC", "-o",
                                 os.path.join(args.out_dir, "perf.data"), "--"] + args.command,
                                stdout=log, stderr=subprocess.STDOUT)
        pid = command_pid(perf)
        copies = snapshot_while_running(perf, pid, args.out_dir) if pid else []
    if perf.returncode != 0:
        print(f"profile_lavapipe: the command (under perf) exited with {perf.returncode}; see "
              f"{args.out_dir}/command.log", file=sys.stderr)

    copies_by_start = collections.defaultdict(list)
    for c in copies:
        copies_by_start[c[1]].append(c)
    starts = sorted(copies_by_start)
    total, hits = 0, collections.Counter()
    for t, ip in samples(args.out_dir):
        total += 1
        copy = copy_of(copies_by_start, starts, t, ip)
        if copy:
            hits[(copy, ip)] += 1
    if not hits:
        sys.exit("profile_lavapipe: no sample fell in code compiled at run time")
    blocks = collections.defaultdict(lambda: [0, {}])  # (copy, block) -> [samples, {address: text}]
    for copy in {c for c, _ in hits}:
        code = disassemble(copy)
        for address, text in code.items():
            blocks[(copy, address // 128)][1][address] = text
    for (copy, ip), n in hits.items():
        blocks[(copy, ip // 128)][0] += n
    compiled = sum(hits.values())
    print(f"{100.0 * compiled / total:.1f} % of {total} samples in code compiled at run time, "
          f"in {len({c for c, _ in hits})} mappings")
    by_mapping = collections.Counter()
    for (copy, _), n in hits.items():
        by_mapping[copy[1]] += n
    for start, n in by_mapping.most_common():
        print(f"   {100.0 * n / total:5.1f} % in the mapping at {start:#x}")
    for (copy, block), (n, code) in sorted(blocks.items(), key=lambda kv: -kv[1][0])[:args.blocks]:
        print(f"== {block * 128:#x} (mapping {copy[1]:#x}): {100.0 * n / total:.2f} %")
        for address in sorted(code):
            share = 100.0 * hits.get((copy, address), 0) / total
            print(f"   {share:5.2f} {address:#x} {code[address]}")


if __name__ == "__main__":
    main()
