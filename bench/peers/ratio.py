# SPDX-License-Identifier: BSD-3-Clause
"""Two commands timed side by side as whole processes (a benchmark, not a test): A and B
run in turn, A B A B ..., RUNS times each after one warm-up of each, and the ratio B/A is
taken pair by pair, so that a drift of the machine's speed during the call moves both.
Prints the median, min and max of each command's wall and CPU seconds (user + system of
the finished children) and of the ratio.

    /usr/bin/python3 bench/peers/ratio.py [-n RUNS] -- 'COMMAND A' 'COMMAND B'

bench/peers/README.md has the commands of the speed table."""
import argparse
import os
import shlex
import statistics
import subprocess
import sys
import time


def timed(command):
    before = os.times()
    start = time.perf_counter()
    subprocess.run(shlex.split(command), check=True, stdout=subprocess.DEVNULL)
    wall = time.perf_counter() - start
    after = os.times()
    cpu = (after.children_user - before.children_user) + (after.children_system - before.children_system)
    return wall, cpu


def summary(name, values, unit):
    return (f"{name:<12} median {statistics.median(values):9.3f}{unit}   "
            f"min {min(values):9.3f}{unit}   max {max(values):9.3f}{unit}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("-n", "--runs", type=int, default=5)
    parser.add_argument("a", metavar="A")
    parser.add_argument("b", metavar="B")
    args = parser.parse_args()
    timed(args.a), timed(args.b)  # warm-up: caches, the page cache, fonts
    runs = {"A": [], "B": []}
    for _ in range(args.runs):
        runs["A"].append(timed(args.a))
        runs["B"].append(timed(args.b))
    print(f"A: {args.a}\nB: {args.b}\n{args.runs} runs each, alternating")
    for name in ("A", "B"):
        print(summary(f"{name} wall", [w for w, _ in runs[name]], " s"))
        print(summary(f"{name} cpu", [c for _, c in runs[name]], " s"))
    ratios = [b[0] / a[0] for a, b in zip(runs["A"], runs["B"])]
    print(summary("B/A wall", ratios, "x"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
