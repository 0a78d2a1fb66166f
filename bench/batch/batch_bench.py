#!/usr/bin/python3
"""Benchmark of `kinelab batch` (issue 16): trials per second with --jobs 1 and --jobs 2,
and the host's own cost per trial, on synthetic trials of configs/hurdling_season.yaml
(scripts/make_batch_trials.py). Runs side by side, alternating, R repetitions each:
  loop   N plain `kinelab run` processes one after another (the peer: what a lab scripts
         without batch; every trial pays a process start, a plugin scan, library loads)
  j1     kinelab batch --jobs 1 --force
  j2     kinelab batch --jobs 2 --force
  j3     kinelab batch --jobs 3 --force (more workers than the 2 cores of the project's
         machine: it shows whether the machine has anything left that two jobs do not use)
A batch runs its trials in long-lived trial workers (docs/batch.md#trial-workers): one
process per job that starts, scans the plugins and loads their libraries once and then
runs trial after trial in-process, through the code of `kinelab run`.
Figures (medians over the repetitions):
  trials/s of j1 and j2 and their ratio (target: j2 >= 1.8 x j1), and of j3;
  the machine during j1, j2, j3: cores busy in user code and in the kernel, idle, and
    waiting for I/O, from /proc/stat before and after each run (every process and
    kernel thread, not only kinelab's), so a ratio can be told apart from a machine that
    is full (j3 no faster than j2) or one that waits (idle cores left during j2);
  HOST COST (the issue's "host's own cost per trial", target < 5 % of a stock trial): the
    CPU time (user + system) of the batch process alone, its workers not counted
    (perf stat --no-inherit over a batch -j1), per trial, as a percentage of a stock
    trial's CPU time (a `kinelab run` process of the loop, all of it), and of the CPU time
    of batch -j1 per trial, workers included (a trial's cost in a batch). It is what the
    batch computes beyond the trials: checking every trial up front, fingerprints,
    starting workers, sending requests, reading each run.json, batch.json, summary.csv;
    CPU time, because on a shared machine wall time moves by 20 % between repetitions.
    Beside it: the check alone (batch --emit-slurm, which checks and runs nothing); and
    batch -j1 minus the loop in CPU time over every process, per trial: what the batch,
    workers included, adds to (or, negative, saves over) running the same trials as
    plain `kinelab run` processes; and the same in wall time ((j1 - loop) / N);
  fixed cost per trial outside its stages (wall time - the sum of its stages'
    duration_s in run.json): for a plain `kinelab run` process of the loop (process
    start, plugin scan, library loads, validation, fingerprint, fsyncs, run.json), and
    for a trial of batch -j1 in its worker (the request, validation, fingerprint, fsyncs,
    run.json, the reply; the worker's start and scan are shared by its trials).
Usage: batch_bench.py --kinelab KINELAB [--trials N] [--repeat R]
"""
import argparse
import json
import os
import platform
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
CONFIG = os.path.join(ROOT, "configs", "hurdling_season.yaml")


def machine():
    model = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), "?")
    mem = next((int(l.split()[1]) // 1024 for l in open("/proc/meminfo") if l.startswith("MemTotal")), 0)
    load = open("/proc/loadavg").read().split()[:3]
    return (f"machine: {platform.node()}, {model}, {os.cpu_count()} cores, {mem} MB RAM, "
            f"Linux {platform.release()}, load average {' '.join(load)} at start")


def read_rows(trials):
    import csv
    return list(csv.DictReader(open(trials)))


def children_cpu():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def loop_run(kinelab, rows, out):
    walls, stages = [], []
    c0 = children_cpu()
    t0 = time.perf_counter()
    for row in rows:
        args = [kinelab, "run", CONFIG, "--out", os.path.join(out, row["trial"]), "--quiet",
                "--threads", str(os.cpu_count())]  # as batch --jobs 1 gives its trials
        for k, v in row.items():
            args += ["--var", f"{k}={v}"]
        s = time.perf_counter()
        subprocess.run(args, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        walls.append(time.perf_counter() - s)
        rec = json.load(open(os.path.join(out, row["trial"], "run.json")))
        stages.append(sum(st["duration_s"] for st in rec["stages"]))
    return time.perf_counter() - t0, walls, stages, children_cpu() - c0


def machine_ticks():
    """The machine's CPU time so far from /proc/stat's first line, in clock ticks: (busy in
    user code, busy in the kernel (system, interrupts), idle, waiting for I/O)."""
    f = [int(x) for x in open("/proc/stat").readline().split()[1:8]]
    user, nice, system, idle, iowait, irq, softirq = f
    return user + nice, system + irq + softirq, idle, iowait


def batch_run(kinelab, trials, out, jobs):
    c0 = children_cpu()
    m0 = machine_ticks()
    t0 = time.perf_counter()
    subprocess.run([kinelab, "batch", CONFIG, "--trials", trials, "--out", out, "--jobs", str(jobs), "--force", "--quiet"],
                   check=True)
    wall = time.perf_counter() - t0
    m1 = machine_ticks()
    hz = os.sysconf("SC_CLK_TCK")
    # Cores of the whole machine (every process and kernel thread) in each state, on average.
    cores = tuple((b - a) / hz / wall for a, b in zip(m0, m1))
    rec = json.load(open(os.path.join(out, "batch.json")))
    return (wall, [t["wall_s"] for t in rec["trials"]], [t["stages_s"] for t in rec["trials"]], children_cpu() - c0,
            cores)


def check_only(kinelab, trials, out, n):
    """CPU time of checking every trial, per trial: batch --emit-slurm checks and runs nothing."""
    c0 = children_cpu()
    subprocess.run([kinelab, "batch", CONFIG, "--trials", trials, "--out", out, "--emit-slurm",
                    os.path.join(out, "x.sbatch")], check=True, stdout=subprocess.DEVNULL)
    return (children_cpu() - c0) / n


def batch_process_cpu(kinelab, trials, out, n):
    """CPU time of the batch process alone (not its trials), per trial, from
    `perf stat --no-inherit` over a batch --jobs 1; None without perf."""
    perf = shutil.which("perf")
    if not perf:
        return None
    stat = os.path.join(out + ".perf")
    r = subprocess.run([perf, "stat", "--no-inherit", "-e", "task-clock", "-x,", "-o", stat, kinelab, "batch", CONFIG,
                        "--trials", trials, "--out", out, "--jobs", "1", "--force", "--quiet"])
    if r.returncode != 0:
        return None
    for line in open(stat):
        f = line.split(",")
        if len(f) > 2 and f[2] == "task-clock":
            return float(f[0]) / 1000 / n
    return None


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--kinelab", required=True)
    ap.add_argument("--trials", type=int, default=40)
    ap.add_argument("--repeat", type=int, default=3)
    a = ap.parse_args()
    print(machine(), flush=True)
    tmp = tempfile.mkdtemp(prefix="kinelab_batch_bench_")
    try:
        data = os.path.join(tmp, "trials")
        subprocess.run(["/usr/bin/python3", os.path.join(ROOT, "scripts", "make_batch_trials.py"), data,
                        "--count", str(a.trials)], check=True, stdout=subprocess.DEVNULL)
        trials = os.path.join(data, "trials.csv")
        rows = read_rows(trials)
        n = len(rows)
        res = {"loop": [], "j1": [], "j2": [], "j3": []}
        checks, owns = [], []
        for r in range(a.repeat):
            checks.append(check_only(a.kinelab, trials, os.path.join(tmp, "check"), n))
            own = batch_process_cpu(a.kinelab, trials, os.path.join(tmp, "own"), n)
            if own is not None:
                owns.append(own)
            res["loop"].append(loop_run(a.kinelab, rows, os.path.join(tmp, "loop")))
            res["j1"].append(batch_run(a.kinelab, trials, os.path.join(tmp, "j1"), 1))
            res["j2"].append(batch_run(a.kinelab, trials, os.path.join(tmp, "j2"), 2))
            res["j3"].append(batch_run(a.kinelab, trials, os.path.join(tmp, "j3"), 3))
            print(f"repetition {r + 1}: loop {res['loop'][-1][0]:.2f} s, batch -j1 {res['j1'][-1][0]:.2f} s, "
                  f"batch -j2 {res['j2'][-1][0]:.2f} s, batch -j3 {res['j3'][-1][0]:.2f} s for {n} trials", flush=True)
        med = {k: statistics.median(x[0] for x in v) for k, v in res.items()}
        trial_wall = statistics.median(statistics.mean(x[1]) for x in res["loop"])
        stage_sum = statistics.median(statistics.mean(x[2]) for x in res["loop"])
        run_fixed = statistics.median(statistics.mean(w - s for w, s in zip(x[1], x[2])) for x in res["loop"])
        worker_fixed = statistics.median(statistics.mean(w - s for w, s in zip(x[1], x[2])) for x in res["j1"])
        wall_diff = (med["j1"] - med["loop"]) / n
        cpu = {k: statistics.median(x[3] for x in v) / n for k, v in res.items()}
        diff = cpu["j1"] - cpu["loop"]
        load = " ".join(open("/proc/loadavg").read().split()[:3])
        print(f"\n{n} trials, median of {a.repeat} repetitions; load average {load} at the end")
        print(f"  stock trial (one `kinelab run` process): {trial_wall * 1000:.1f} ms wall (stages {stage_sum * 1000:.1f} ms),"
              f" {cpu['loop'] * 1000:.1f} ms CPU")
        print(f"  loop of kinelab run : {n / med['loop']:.2f} trials/s")
        print(f"  batch --jobs 1      : {n / med['j1']:.2f} trials/s")
        print(f"  batch --jobs 2      : {n / med['j2']:.2f} trials/s")
        print(f"  ratio 2 jobs / 1 job: {med['j1'] / med['j2']:.2f} (target >= 1.8)")
        print(f"  batch --jobs 3      : {n / med['j3']:.2f} trials/s = {med['j1'] / med['j3']:.2f} x one job (more workers"
              " than cores: if it is no faster than 2 jobs, the machine has no more to give)")
        ncpu = os.cpu_count()
        for k in ("j1", "j2", "j3"):
            c = [statistics.median(x[4][i] for x in res[k]) for i in range(4)]
            print(f"  machine during -{k}  : of {ncpu} cores, {c[0]:.2f} busy in user code, {c[1]:.2f} in the kernel,"
                  f" {c[2]:.2f} idle, {c[3]:.2f} waiting for I/O (/proc/stat, every process and kernel thread)")
        if owns:
            own = statistics.median(owns)
            print(f"  HOST COST (CPU)     : {own * 1000:.2f} ms per trial = {100 * own / cpu['loop']:.1f} % of a stock"
                  " trial's CPU time (target < 5 %): the batch process alone, its workers not counted"
                  f" (perf stat --no-inherit, batch -j1); {100 * own / cpu['j1']:.1f} % of batch -j1's CPU time per"
                  f" trial, workers included ({cpu['j1'] * 1000:.1f} ms)")
        else:
            print("  HOST COST (CPU)     : not measured (no perf; the batch process alone needs perf stat --no-inherit)")
        print(f"    of which checking : {statistics.median(checks) * 1000:.2f} ms CPU per trial (batch --emit-slurm; includes"
              " the one process start and plugin scan spread over the trials)")
        print(f"  batch -j1 - loop    : {diff * 1000:+.2f} ms CPU per trial = {100 * diff / cpu['loop']:+.1f} % of a stock"
              f" trial (every process: batch -j1 {cpu['j1'] * 1000:.1f} ms - loop {cpu['loop'] * 1000:.1f} ms per trial;"
              " negative: the batch with its workers uses less than plain `kinelab run` processes)")
        print(f"  same in wall time   : {wall_diff * 1000:+.1f} ms per trial = {100 * wall_diff / trial_wall:+.1f} % of a stock"
              " trial's wall time ((j1 - loop) / N; noisy on a shared machine)")
        print(f"  run process fixed   : {run_fixed * 1000:.1f} ms wall per trial = {100 * run_fixed / trial_wall:.1f} % of a"
              " stock trial (a plain `kinelab run` process of the loop - its stages: process start, plugin scan, library"
              " loads, validation, fingerprint, fsyncs, run.json)")
        print(f"  batch trial fixed   : {worker_fixed * 1000:.1f} ms wall per trial = {100 * worker_fixed / trial_wall:.1f} % of"
              " a stock trial (a batch -j1 trial in its worker, request to reply - its stages: validation, fingerprint,"
              " fsyncs, run.json; the worker's start and plugin scan are shared by its trials)")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
