#!/usr/bin/python3
"""kinelab batch runs its trials in long-lived trial workers (docs/batch.md#trial-workers):
  1. several trials per worker: 7 trials with --jobs 2 start 2 workers, each runs several
     trials (batch.json: workers_started, each trial's worker pid); no worker is left;
     each trial's log holds that trial's output only;
  2. a crash mid-batch (SIGSEGV in trial b of a, b, c, d with --jobs 1) kills b's worker
     only: b is "killed by SIGSEGV", a fresh worker runs c and d, which are ok;
  3. no state leaks from one trial into the next in the same worker: a failing trial
     followed by an ok one gives the second a clean run.json, run.log and log file;
  4. a batch trial's run.json, run.log and log equal what `kinelab run` writes for the
     same trial into the same folder, timings apart;
  5. a worker is replaced after 100 trials (101 trials, --jobs 1: two workers, 100 + 1);
  6. SIGTERM to the batch alone (kill) is passed on to the busy workers: exit 130,
     batch.json "interrupted", no trial left "running", no temporary file, no worker left;
     the rerun finishes the rest and reuses what had finished.
Usage: worker_test.py KINELAB FIXTURE_PLUGIN_DIR
"""
import json
import os
import re
import shutil
import subprocess
import signal
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
CONFIG = os.path.join(HERE, "fixtures", "worker.yaml")
TRUTH = os.path.join(HERE, "..", "..", "data", "hurdling", "truth", "points3d.csv")
kinelab, plugins = sys.argv[1], sys.argv[2]
failures = []


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what, flush=True)
    if not cond:
        failures.append(what)


def batch(tmp, name, rows, jobs, header="trial,crash,points"):
    trials = os.path.join(tmp, name + ".csv")
    with open(trials, "w") as f:
        f.write(header + "\n" + "".join(r + "\n" for r in rows))
    out = os.path.join(tmp, name)
    r = subprocess.run([kinelab, "batch", CONFIG, "--trials", trials, "--out", out, "--jobs", str(jobs),
                        "--plugin-path", plugins], capture_output=True, text=True)
    with open(os.path.join(out, "batch.json")) as f:
        rec = json.load(f)
    return r, rec, {t["trial"]: t for t in rec["trials"]}, out


def read(path):
    with open(path) as f:
        return f.read()


def alive(pid):
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().split(") ")[1][0] != "Z"
    except OSError:
        return False


def without_timings(run_json):
    """run.json without its times: the start, the durations, and the size and SHA-256 of
    run.log, which holds time stamps and durations (compared on its own below)."""
    rec = json.loads(run_json)
    for k in ("started_utc", "duration_s"):
        rec.pop(k, None)
    for s in rec.get("stages", []):
        s.pop("duration_s", None)
    for a in rec.get("artifacts", []):
        if a["path"] == "run.log":
            a.pop("sha256"), a.pop("bytes")
    return rec


def log_without_timings(text):
    text = re.sub(r"^\[\d\d:\d\d:\d\d\.\d{3}\] ", "", text, flags=re.M)
    return re.sub(r"done in [0-9.]+ s", "done", text)


def main():
    tmp = tempfile.mkdtemp(prefix="kinelab_batch_worker_")
    try:
        # 1. several trials per worker
        names = [f"t{i}" for i in range(1, 8)]
        r, rec, st, out = batch(tmp, "many", [f"{n},," for n in names], 2)
        print(r.stderr)
        check(r.returncode == 0 and all(st[n]["status"] == "ok" for n in names), "7 trials, --jobs 2: all ok")
        pids = {st[n]["worker"] for n in names}
        check(rec["workers_started"] == 2, f"two workers started (batch.json workers_started {rec['workers_started']})")
        check(len(pids) == 2 and 0 not in pids, f"the trials name the two workers' pids: {sorted(pids)}")
        check(max(sum(1 for n in names if st[n]["worker"] == p) for p in pids) >= 2, "a worker ran several trials")
        check(not any(alive(p) for p in pids), "no worker outlives its batch")
        own = True
        for n in names:
            log = read(os.path.join(out, ".batch", "logs", n + ".log"))
            others = [m for m in names if m != n and os.path.join(out, m) in log]
            own = own and os.path.join(out, n) in log and not others
        check(own, "each trial's log names its own folder and no other trial's")

        # 2. a crash mid-batch: its worker dies, a fresh one runs the rest
        r, rec, st, out = batch(tmp, "crash", ["a,,", "b,true,", "c,,", "d,,"], 1)
        print(r.stderr)
        check(r.returncode == 1, "a crashing trial: exit 1")
        check(st["b"]["status"] == "failed" and st["b"]["exit"] == "killed by SIGSEGV" and "SIGSEGV" in st["b"]["error"],
              f"b failed, killed by SIGSEGV: {st['b']}")
        check(all(st[n]["status"] == "ok" for n in "acd"), "a, c and d are ok")
        check(rec["workers_started"] == 2, f"a second worker started after the crash ({rec['workers_started']})")
        check(st["a"]["worker"] == st["b"]["worker"] != st["c"]["worker"] == st["d"]["worker"],
              "a and b ran in the first worker, c and d in a fresh one")
        rows = read(os.path.join(out, "summary.csv")).splitlines()
        check(rows[2] == "b,failed," and rows[3].startswith("c,ok,") and rows[3] != "c,ok,", f"summary rows: {rows}")

        # 3. a failing trial, then an ok one, in the same worker
        broken = os.path.join(tmp, "broken_points.csv")
        with open(TRUTH) as f:
            lines = f.readlines()
        with open(broken, "w") as f:
            f.writelines(lines[:3] + ["3,0.0,1.5\n"])  # a row with too few fields
        r, rec, st, out = batch(tmp, "leak", [f"bad,,{broken}", "good,,"], 1)
        print(r.stderr)
        check(st["bad"]["status"] == "failed" and "broken_points.csv" in st["bad"]["error"],
              "the broken trial failed, naming its file: " + st["bad"].get("error", "")[:200])
        check(st["good"]["status"] == "ok" and st["good"]["worker"] == st["bad"]["worker"],
              "the next trial ran in the same worker and is ok")
        good = os.path.join(out, "good")
        good_json = read(os.path.join(good, "run.json"))
        good_rec = json.loads(good_json)
        check(good_rec["status"] == "ok" and "error" not in good_rec and
              all(s["status"] == "ok" and "error" not in s for s in good_rec["stages"]),
              "its run.json: ok, no error, every stage ok")
        good_log = read(os.path.join(good, "run.log"))
        check("broken_points" not in good_log and "error" not in good_log and os.path.join(out, "bad") not in good_log,
              "its run.log has nothing of the failed trial")
        trial_log = read(os.path.join(out, ".batch", "logs", "good.log"))
        check("broken_points" not in trial_log and "error" not in trial_log, "its log file neither: " + trial_log[:200])
        bad_log = read(os.path.join(out, ".batch", "logs", "bad.log"))
        check("broken_points.csv" in bad_log and "error" in bad_log, "the failed trial's log has its error")

        # 4. the same trial by `kinelab run`, into the same folder
        args = [kinelab, "run", CONFIG, "--out", good, "--quiet", "--threads", str(max(1, os.cpu_count())),
                "--var", "trial=good", "--var", "crash=", "--var", "points=", "--plugin-path", plugins]
        run = subprocess.run(args, capture_output=True, text=True)
        check(run.returncode == 0, "kinelab run of the same trial: exit 0 " + run.stderr[-300:])
        check(without_timings(read(os.path.join(good, "run.json"))) == without_timings(good_json),
              "run.json equals kinelab run's, timings apart")
        check(log_without_timings(read(os.path.join(good, "run.log"))) == log_without_timings(good_log) and good_log,
              "run.log equals kinelab run's, time stamps and durations apart")
        check(log_without_timings(run.stdout + run.stderr) == log_without_timings(trial_log) and trial_log,
              "the trial's log equals what kinelab run printed, its duration apart")

        # 5. a worker is replaced after 100 trials
        names = [f"r{i:03d}" for i in range(101)]
        r, rec, st, out = batch(tmp, "recycle", [f"{n},," for n in names], 1)
        check(r.returncode == 0 and rec["counts"]["ok"] == 101, "101 trials, --jobs 1: all ok " + r.stderr[-300:])
        first = {st[n]["worker"] for n in names[:100]}
        check(rec["workers_started"] == 2 and len(first) == 1 and st[names[100]]["worker"] not in first,
              f"one worker ran the first 100 trials, a fresh one the 101st (workers_started {rec['workers_started']})")

        # 6. SIGTERM to the batch process alone, half-way
        names = [f"s{i:03d}" for i in range(400)]
        trials = os.path.join(tmp, "stop.csv")
        with open(trials, "w") as f:
            f.write("trial,crash,points\n" + "".join(f"{n},,\n" for n in names))
        out = os.path.join(tmp, "stop")
        cmd = [kinelab, "batch", CONFIG, "--trials", trials, "--out", out, "--jobs", "2", "--plugin-path", plugins]
        proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        deadline = time.time() + 60
        while time.time() < deadline and not os.path.exists(os.path.join(out, names[20], "run.json")):
            time.sleep(0.005)
        proc.send_signal(signal.SIGTERM)
        _, err = proc.communicate(timeout=60)
        rec = json.loads(read(os.path.join(out, "batch.json")))
        check(proc.returncode == 130 and rec["status"] == "interrupted", f"SIGTERM: exit 130, interrupted (got {proc.returncode})")
        check(rec["counts"]["not_run"] > 0, f"trials not run are listed: {rec['counts']}")
        states = {}
        for n in names:
            rj = os.path.join(out, n, "run.json")
            if os.path.exists(rj):
                states[n] = json.loads(read(rj))["status"]
        check(set(states.values()) <= {"ok", "interrupted"}, f"no run.json left running: {sorted(set(states.values()))}")
        temps = [f for d, _, fs in os.walk(out) for f in fs if ".tmp-" in f]
        check(not temps, f"no temporary file left ({temps[:3]})")
        pids = {t["worker"] for t in rec["trials"] if t.get("worker")}
        check(pids and not any(alive(p) for p in pids), "no worker of the stopped batch runs on")
        done = {n for n, s in states.items() if s == "ok"}
        r = subprocess.run(cmd, capture_output=True, text=True)
        rec = json.loads(read(os.path.join(out, "batch.json")))
        reused = {t["trial"] for t in rec["trials"] if t["reused"]}
        check(r.returncode == 0 and rec["counts"]["ok"] == 400 and done <= reused and len(reused) < 400,
              f"the rerun finishes the rest, reusing the {len(done)} finished trials")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    print(f"{len(failures)} failures", flush=True)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
