#!/usr/bin/python3
"""End-to-end benchmark driver (issue 3, "Reconstruction", second benchmark).

Generates the two-camera capture once (make_capture.py: 30 landmarks, cam_a 150 fps x 40 000
frames, cam_b 75 fps x 20 000 frames, i.e. 1.2 M point-frames on the common 150 Hz base),
then runs, alternately and `--repeat` times each:
  kinelab   KINELAB run e2e.yaml --out DIR   (read CSV, calibrate, sync, reconstruct, write CSV)
  python    /usr/bin/python3 pipeline_numpy.py CAPTURE DIR   (the same steps in numpy/scipy/cv2)
each under `/usr/bin/time -v`: wall clock of the whole process (start-up and imports included)
and its peak RSS ("Maximum resident set size"). Prints the medians, the speed ratio, both
peak RSS values and kinelab's peak RSS / data size, where

  data size = 8 bytes x (sum over cameras of frames x landmarks x 2    (2D inputs, u and v)
                         + base samples x landmarks x 3)               (3D output, X Y Z)
            = 8 x (40 000 x 30 x 2 + 20 000 x 30 x 2 + 40 000 x 30 x 3) = 57.6 MB (10^6 bytes)

and checks the 3D points (untimed): kinelab and the Python peer miss the same points and
differ by less than 10% of the RMS 3D error against the truth (the noise's own effect; the
two triangulation estimators differ to second order in the image residual), and kinelab
equals the peer's read/calibration/sync followed by reconstruct.dlt's own estimator (DLT
least squares in numpy) to 1 nm (to 0.5 um + 1 nm in the lab-like variant, whose output has
6 decimals). Exits 1 when they disagree or a run fails.

Two variants, both by default (--variant): the project's capture (e2e.yaml: decimals 9 and
the residual file) and a lab-like one (e2e_lab.yaml: the same cameras, decimals 6, no
residual file; the peer writes '%.6f' and no residual file). Prints a machine line first
(CPU model, cores, the kernel's THP mode, kernel release, the triangulation kernel's
instruction set and the system time that first touching 100 MiB of fresh memory costs,
right after a free and after 3 s idle, both from bench_e2e_probe) and, per variant, the load average, wall, CPU, user
and system time, minor page faults and peak RSS of both sides (medians), and issue 9's
targets as met/MISSED (a miss does not fail the run): wall ratio >= 20x, CPU ratio >= 10x,
kinelab's system time < 10 % of its CPU time, < 5 000 minor faults, peak RSS < 3x data.

Builds nothing: pass the kinelab binary (`cmake --build BUILD --target bench_e2e` does).

Usage: /usr/bin/python3 bench/e2e/run_e2e.py --kinelab BUILD/bin/kinelab [--probe BUILD/bin/bench_e2e_probe]
           [--work DIR] [--repeat 3] [--frames-a 40000] [--threads N] [--variant project|lab|both]
           [--idle-start 3]

After each repetition kinelab runs once more after --idle-start seconds of idleness (default
3; 0: not), into its own folder; the medians of those runs are printed beside the targets
(not part of them): on a virtual machine that hands freed memory back to its hypervisor,
kinelab's system time depends on when it starts, and this line shows by how much.
"""

import argparse
import io
import json
import os
import pathlib
import platform
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

HERE = pathlib.Path(__file__).resolve().parent
PYTHON = "/usr/bin/python3"
TIME = "/usr/bin/time"
# Issue 9's targets: wall and CPU time against the peer, the system's share of kinelab's
# CPU time and its page faults (which do not depend on the CPU), and issue 3's memory.
SPEED_TARGET = 20.0
CPU_TARGET = 10.0
SYSTEM_SHARE_TARGET = 0.10
FAULTS_TARGET = 5000
MEMORY_TARGET = 3.0
# kinelab vs the Python peer (cv2.triangulatePoints' homogeneous SVD vs reconstruct.dlt's
# inhomogeneous least squares): the estimators differ to second order in the image residual
# (measured: 0.14 mm at the few points with a 2-3 px residual, RMS 3 um); required: an order
# of magnitude under the noise's own effect, max |difference| < 10% of the RMS 3D error vs truth.
AGREEMENT_FRACTION = 0.1
# kinelab vs the same read/calibration/sync in numpy with reconstruct.dlt's own estimator:
# identical arithmetic up to rounding (spline solves, 3x3 solves; measured 8e-15 m). 1 nm
# leaves 10^5 of margin and is still 10^4 below what a real difference (a different spline
# end condition, a sync offset of 0.01 frame) would give.
REFERENCE_LIMIT_M = 1e-9


# Pipeline steps as both sides report them: kinelab stage ids (run.json) and the Python
# peer's laps (its stderr), in pipeline order.
STEPS = [("read", ("cam_a", "cam_b"), "read"), ("calibrate", ("calib",), "calibrate"),
         ("sync", ("sync",), "sync"), ("reconstruct", ("recon",), "reconstruct"),
         ("write CSV", ("export",), "write")]


def timed(cmd, log_path, env=None):
    """Runs cmd under /usr/bin/time -v; returns wall s, CPU s (user + system), peak RSS bytes."""
    start = time.perf_counter()
    with open(log_path, "w") as log:
        proc = subprocess.run([TIME, "-v"] + cmd, stdout=log, stderr=subprocess.STDOUT, env=env)
    wall = time.perf_counter() - start
    text = pathlib.Path(log_path).read_text()
    if proc.returncode != 0:
        sys.stderr.write(text[-4000:])
        raise SystemExit(f"failed (exit {proc.returncode}): {' '.join(cmd)}; log {log_path}")
    rss = re.search(r"Maximum resident set size \(kbytes\): (\d+)", text)
    user = re.search(r"User time \(seconds\): ([0-9.]+)", text)
    system = re.search(r"System time \(seconds\): ([0-9.]+)", text)
    minor = re.search(r"Minor \(reclaiming a frame\) page faults: (\d+)", text)
    if not (rss and user and system and minor):
        raise SystemExit(f"no 'Maximum resident set size', CPU times or page faults in {log_path}: is {TIME} GNU time?")
    return {"wall": wall, "user": float(user.group(1)), "system": float(system.group(1)),
            "cpu": float(user.group(1)) + float(system.group(1)), "rss": int(rss.group(1)) * 1024,
            "minor_faults": int(minor.group(1)), "log": text}


def stage_times(name, run, out_dir):
    """Seconds per STEPS entry: kinelab's from run.json, the peer's from its log."""
    if name == "kinelab":
        stages = {s["id"]: s["duration_s"] for s in json.loads((out_dir / "run.json").read_text())["stages"]}
        return [sum(stages.get(i, 0.0) for i in ids) for _, ids, _ in STEPS]
    laps = dict(re.findall(r"^(\w+)\s+([0-9.]+) s$", run["log"], flags=re.M))
    return [float(laps.get(lap, "nan")) for _, _, lap in STEPS]


def read_csv_with_empty_cells(path):
    """A numeric CSV with one header row; empty cells and nan become NaN."""
    text = pathlib.Path(path).read_text()
    body = text.split("\n", 1)[1]
    body = re.sub(r"(?<=,)(?=,|\n|$)", "nan", body)
    return np.loadtxt(io.StringIO(body), delimiter=",", ndmin=2)


def reference_dlt_ls(capture, params):
    """pipeline_numpy.py's read, calibration and sync, then reconstruct.dlt's own estimator (the
    inhomogeneous DLT least squares of Abdel-Aziz & Karara 1971, 3x3 normal equations per point), in numpy:
    points (samples x landmarks x 3) and residual_px. Untimed; isolates kinelab's arithmetic
    from the estimator difference to cv2.triangulatePoints."""
    sys.path.insert(0, str(HERE))
    sys.dont_write_bytecode = True  # no __pycache__ in the source tree
    import pipeline_numpy as peer
    tracks, control, images = peer.read_capture(capture, params)
    projections = peer.calibrate_all(params, control, images)
    _, _, synced = peer.sync_all(params, tracks)
    ps = [projections[c["name"]] for c in params["cameras"]]
    u = np.stack([s[0] for s in synced], axis=-1)  # samples x landmarks x cameras
    v = np.stack([s[1] for s in synced], axis=-1)
    seen = ~(np.isnan(u) | np.isnan(v)).any(axis=-1)
    rows, rhs = [], []
    for c, p in enumerate(ps):
        uc, vc = u[seen][:, c, None], v[seen][:, c, None]
        rows += [p[0, :3] - uc * p[2, :3], p[1, :3] - vc * p[2, :3]]
        rhs += [uc[:, 0] * p[2, 3] - p[0, 3], vc[:, 0] * p[2, 3] - p[1, 3]]
    a = np.stack(rows, axis=1)  # points x 2C x 3
    b = np.stack(rhs, axis=1)
    xyz = np.linalg.solve(np.einsum("nij,nik->njk", a, a), np.einsum("nij,ni->nj", a, b))
    sq = 0.0
    for c, p in enumerate(ps):
        pu, pv = peer.project(p, xyz)
        sq = sq + (pu - u[seen][:, c]) ** 2 + (pv - v[seen][:, c]) ** 2
    points = np.full(seen.shape + (3,), np.nan)
    points[seen] = xyz
    residual_px = np.full(seen.shape, np.nan)
    residual_px[seen] = np.sqrt(sq / len(ps))
    return points, residual_px


def compare(kinelab_dir, python_dir, capture_dir, params, residuals=True):
    """Differences between the two outputs, and each one's error against the truth (and of
    the residual files, with `residuals`)."""
    truth = np.load(capture_dir / "truth.npz")
    k = read_csv_with_empty_cells(kinelab_dir / "points3d.csv")
    p = read_csv_with_empty_cells(python_dir / "points3d.csv")
    if k.shape != p.shape or np.any(k[:, 0] != p[:, 0]):
        raise SystemExit(f"points3d.csv differ in shape or frames: kinelab {k.shape}, python {p.shape}")
    if np.any(k[:, 0] != truth["k"]):
        raise SystemExit("kinelab's frames are not the common base's samples k")
    n = len(truth["xyz_m"])
    kx, px = k[:, 2:].reshape(n, -1, 3), p[:, 2:].reshape(n, -1, 3)
    k_missing, p_missing = np.isnan(kx).any(axis=2), np.isnan(px).any(axis=2)
    both = ~k_missing & ~p_missing
    diff = np.abs(kx[both] - px[both])
    err_k = np.linalg.norm(kx[both] - truth["xyz_m"][both], axis=1)
    err_p = np.linalg.norm(px[both] - truth["xyz_m"][both], axis=1)
    ref_points, ref_residual = reference_dlt_ls(capture_dir, params)
    ref_missing = np.isnan(ref_points).any(axis=2)
    ref_both = ~k_missing & ~ref_missing
    result = {
        "ref_missing_mismatch": int((k_missing != ref_missing).sum()),
        "ref_max_diff_m": float(np.abs(kx[ref_both] - ref_points[ref_both]).max()),
        "points": int(both.size), "reconstructed": int(both.sum()),
        "missing_mismatch": int((k_missing != p_missing).sum()),
        "max_diff_m": float(diff.max()), "rms_diff_m": float(np.sqrt((diff ** 2).mean())),
        "rms_err_kinelab_m": float(np.sqrt((err_k ** 2).mean())), "max_err_kinelab_m": float(err_k.max()),
        "rms_err_python_m": float(np.sqrt((err_p ** 2).mean())), "max_err_python_m": float(err_p.max()),
    }
    if residuals:
        kr = read_csv_with_empty_cells(kinelab_dir / "points3d_residuals.csv")
        pr = read_csv_with_empty_cells(python_dir / "points3d_residuals.csv")
        result["max_residual_diff_px"] = float(np.abs(kr[:, 2::2][both] - pr[:, 2::2][both]).max())
        result["ref_max_residual_diff_px"] = float(np.abs(kr[:, 2::2][ref_both] - ref_residual[ref_both]).max())
        result["mean_residual_kinelab_px"] = float(np.nanmean(kr[:, 2::2][both]))
    else:
        for name in ("points3d_residuals.csv",):
            if (kinelab_dir / name).exists() or (python_dir / name).exists():
                raise SystemExit(f"{name} written although the lab-like run asks for no residual file")
    return result


def cpu_model():
    """The CPU's model name with its family and model numbers (/proc/cpuinfo; a virtual
    machine may show only a short name), or the platform's processor string."""
    fields = {}
    try:
        for line in pathlib.Path("/proc/cpuinfo").read_text().splitlines():
            key, _, value = line.partition(":")
            fields.setdefault(key.strip(), value.strip())
    except OSError:
        pass
    if "model name" not in fields:
        return platform.processor() or "unknown CPU"
    return f"{fields['model name']} (family {fields.get('cpu family', '?')}, model {fields.get('model', '?')})"


def thp_mode():
    """The kernel's transparent-huge-page mode (the bracketed word), or 'unknown'."""
    try:
        text = pathlib.Path("/sys/kernel/mm/transparent_hugepage/enabled").read_text()
        return re.search(r"\[(\w+)\]", text).group(1)
    except (OSError, AttributeError):
        return "unknown"


def instruction_set(probe):
    """The triangulation kernel's instruction set (dlt::triangulation_kernel()) as the
    probe program prints it, with the environment of the runs."""
    if probe is None or not os.access(probe, os.X_OK):
        return "unknown (no --probe binary)"
    return subprocess.run([str(probe)], check=True, capture_output=True, text=True).stdout.strip()


FRESH_MEMORY_MIB = 100


def fresh_memory_cost(probe):
    """What first touching 100 MiB of fresh memory costs in system time on this machine,
    from `bench_e2e_probe --fresh-memory 100` (about 10 s): right after another process freed
    as much, and after 3 s of idleness, when a virtual machine with free page reporting has
    handed the freed memory back to its hypervisor (docs/benchmarks.md, "System time on this
    VM"). Part of the machine line: kinelab's system share depends on it more than on the
    CPU."""
    if probe is None or not os.access(probe, os.X_OK):
        return "not measured (no --probe binary)"
    r = subprocess.run([str(probe), "--fresh-memory", str(FRESH_MEMORY_MIB)], capture_output=True, text=True)
    f = dict(kv.split("=", 1) for kv in r.stdout.split()) if r.returncode == 0 else {}
    if not {"fresh", "idle", "reporting"} <= f.keys():
        return f"not measured ({r.stderr.strip() or 'the probe printed no figures'})"
    return (f"first touch of {FRESH_MEMORY_MIB} MiB costs {f['fresh']} ms of system time right after a free, "
            f"{f['idle']} ms after 3 s idle (free page reporting {f['reporting']})")


# The two captures of issue 9: the project's (export with 9 decimals and the residual file)
# and a lab-like one (the same cameras, 6 decimals, no residual file). `reference_limit_m`:
# kinelab vs the numpy DLT least squares on the same steps, to rounding (REFERENCE_LIMIT_M),
# plus half of the written unit when the output is rounded to 6 decimals (0.5 um).
VARIANTS = {
    "project": {"yaml": "e2e.yaml", "peer_args": [], "residuals": True, "reference_limit_m": REFERENCE_LIMIT_M,
                "label": "project's capture: export decimals 9, residual file"},
    "lab": {"yaml": "e2e_lab.yaml", "peer_args": ["--lab"], "residuals": False,
            "reference_limit_m": 0.5e-6 + REFERENCE_LIMIT_M,
            "label": "lab-like capture: export decimals 6, no residual file"},
}


def run_variant(name, variant, args, kinelab, work, capture, params, env, machine):
    """Runs kinelab and the peer alternately on one variant; prints the medians and checks;
    returns the list of missed targets."""
    landmarks = len(params["landmarks"])
    data_bytes = 8 * (sum(c["frames"] * landmarks * 2 for c in params["cameras"])
                      + params["base"]["samples"] * landmarks * 3)
    runs = {"kinelab": [], "python": []}
    steps = {"kinelab": [], "python": []}
    idle_runs = []

    def kinelab_cmd(out):
        cmd = [str(kinelab), "run", str(capture / variant["yaml"]), "--out", str(out)]
        return cmd + ["--threads", str(args.threads)] if args.threads else cmd

    load_before = os.getloadavg()[0]
    for i in range(args.repeat):
        for who in ("kinelab", "python"):
            out = work / f"{name}_{who}_out"
            shutil.rmtree(out, ignore_errors=True)
            if who == "kinelab":
                cmd = kinelab_cmd(out)
            else:
                cmd = [PYTHON, str(HERE / "pipeline_numpy.py"), str(capture), str(out)] + variant["peer_args"]
            run = timed(cmd, work / f"{name}_{who}_{i + 1}.log", env)
            runs[who].append(run)
            steps[who].append(stage_times(who, run, out))
            print(f"{name} run {i + 1}/{args.repeat} {who:8s} wall {run['wall']:7.3f} s  user {run['user']:6.3f} s  "
                  f"system {run['system']:6.3f} s  minor faults {run['minor_faults']:7d}  "
                  f"peak RSS {run['rss'] / 1e6:7.1f} MB", flush=True)
        if args.idle_start > 0:
            # The same kinelab run once more, after the machine sat idle: on a virtual machine
            # with free page reporting the memory the peer freed is the hypervisor's again by
            # then, and kinelab pays for it page by page (docs/benchmarks.md, "System time on
            # this VM"). Reported beside the targets, not part of them.
            out = work / f"{name}_kinelab_idle_out"
            shutil.rmtree(out, ignore_errors=True)
            time.sleep(args.idle_start)
            run = timed(kinelab_cmd(out), work / f"{name}_kinelab_idle_{i + 1}.log", env)
            idle_runs.append(run)
            print(f"{name} run {i + 1}/{args.repeat} kinelab, started after {args.idle_start:g} s idle: wall "
                  f"{run['wall']:7.3f} s  user {run['user']:6.3f} s  system {run['system']:6.3f} s", flush=True)
    load_after = os.getloadavg()[0]

    cmp = compare(work / f"{name}_kinelab_out", work / f"{name}_python_out", capture, params, variant["residuals"])
    keys = ("wall", "cpu", "user", "system", "rss", "minor_faults")
    med = {who: {key: statistics.median(r[key] for r in runs[who]) for key in keys} for who in runs}
    t_k, t_p = med["kinelab"]["wall"], med["python"]["wall"]
    ratio = t_p / t_k
    cpu_ratio = med["python"]["cpu"] / med["kinelab"]["cpu"]
    mem_ratio = med["kinelab"]["rss"] / data_bytes
    system_share = med["kinelab"]["system"] / med["kinelab"]["cpu"]
    cams = ", ".join(f"{c['name']} {c['fps']:g} fps x {c['frames']}" for c in params["cameras"])
    print()
    print(f"End-to-end, {variant['label']} ({variant['yaml']})")
    print(f"  {landmarks} landmarks, {cams}; common base {params['base']['samples']} samples = "
          f"{params['point_frames']} point-frames; medians of {args.repeat} runs")
    print(f"  machine: {machine}; load average {load_before:.1f} before, {load_after:.1f} after")
    print(f"  data held in memory (2D inputs + 3D output, doubles): {data_bytes / 1e6:.1f} MB")
    print(f"{'':22s}{'wall s':>9s}{'CPU s':>9s}{'user s':>9s}{'system s':>10s}{'minor faults':>14s}"
          f"{'peak RSS MB':>13s}{'RSS/data':>10s}")
    for who, label in (("kinelab", "kinelab run"), ("python", "python (numpy/cv2)")):
        m = med[who]
        print(f"{label:22s}{m['wall']:9.3f}{m['cpu']:9.3f}{m['user']:9.3f}{m['system']:10.3f}{m['minor_faults']:14.0f}"
              f"{m['rss'] / 1e6:13.1f}{m['rss'] / data_bytes:10.2f}")
    print(f"per step (s, median)  {'kinelab':>10s}{'python':>10s}{'ratio':>10s}")
    for j, (label, _, _) in enumerate(STEPS):
        sk = statistics.median(x[j] for x in steps["kinelab"])
        sp = statistics.median(x[j] for x in steps["python"])
        print(f"  {label:20s}{sk:10.3f}{sp:10.3f}{(sp / sk if sk > 0 else float('inf')):10.1f}")
    rest_k = t_k - statistics.median(sum(x) for x in steps["kinelab"])
    rest_p = t_p - statistics.median(sum(x) for x in steps["python"])
    print(f"  {'start-up, exit':20s}{rest_k:10.3f}{rest_p:10.3f}   (wall minus the steps; python: imports)")
    if idle_runs:
        idle = {key: statistics.median(r[key] for r in idle_runs) for key in ("wall", "cpu", "user", "system")}
        print(f"  kinelab started after {args.idle_start:g} s idle instead of right after the peer (not a target): wall "
              f"{idle['wall']:.3f} s, CPU {idle['cpu']:.3f} s (user {idle['user']:.3f} + system {idle['system']:.3f}), "
              f"system share {100 * idle['system'] / idle['cpu']:.1f} %")
    targets = [
        (f"speed ratio python / kinelab (wall): {ratio:.1f}x", ratio >= SPEED_TARGET, f">= {SPEED_TARGET:g}x"),
        (f"CPU-time ratio python / kinelab (user + system): {cpu_ratio:.1f}x", cpu_ratio >= CPU_TARGET,
         f">= {CPU_TARGET:g}x"),
        (f"kinelab system time / CPU time: {100 * system_share:.1f} %", system_share < SYSTEM_SHARE_TARGET,
         f"< {100 * SYSTEM_SHARE_TARGET:g} %"),
        (f"kinelab minor page faults: {med['kinelab']['minor_faults']:.0f}",
         med["kinelab"]["minor_faults"] < FAULTS_TARGET, f"< {FAULTS_TARGET}"),
        (f"kinelab peak RSS / data size: {mem_ratio:.2f}", mem_ratio < MEMORY_TARGET, f"< {MEMORY_TARGET:g}"),
    ]
    missed = []
    for text, met, target in targets:
        print(f"{text} (target {target}: {'met' if met else 'MISSED'})")
        if not met:
            missed.append(f"{name}: {text}")
    line = (f"agreement: {cmp['reconstructed']} of {cmp['points']} points reconstructed by both, "
            f"{cmp['missing_mismatch']} missing in one only; max |kinelab - python| {cmp['max_diff_m'] * 1e3:.3g} mm "
            f"(RMS {cmp['rms_diff_m'] * 1e3:.3g} mm)")
    if variant["residuals"]:
        line += f", max residual difference {cmp['max_residual_diff_px']:.3g} px"
    print(line)
    line = (f"error vs truth: kinelab RMS {cmp['rms_err_kinelab_m'] * 1e3:.3f} mm (max "
            f"{cmp['max_err_kinelab_m'] * 1e3:.2f}), python RMS {cmp['rms_err_python_m'] * 1e3:.3f} mm (max "
            f"{cmp['max_err_python_m'] * 1e3:.2f})")
    if variant["residuals"]:
        line += f"; mean RMS reprojection residual {cmp['mean_residual_kinelab_px']:.3f} px"
    print(line)
    line = (f"same steps with reconstruct.dlt's estimator (DLT least squares) in numpy: max |kinelab - numpy| "
            f"{cmp['ref_max_diff_m']:.3g} m (limit {variant['reference_limit_m']:.3g} m)")
    if variant["residuals"]:
        line += f", max residual difference {cmp['ref_max_residual_diff_px']:.3g} px"
    print(line + f", {cmp['ref_missing_mismatch']} missing in one only")
    print()
    limit = AGREEMENT_FRACTION * cmp["rms_err_kinelab_m"]
    if cmp["missing_mismatch"] or not cmp["max_diff_m"] < limit:
        raise SystemExit(f"{name}: kinelab and python disagree (limit {limit * 1e3:.3g} mm, missing mismatch "
                         f"{cmp['missing_mismatch']}); outputs in {work}")
    if cmp["ref_missing_mismatch"] or not cmp["ref_max_diff_m"] < variant["reference_limit_m"]:
        raise SystemExit(f"{name}: kinelab and the numpy DLT least squares disagree (limit "
                         f"{variant['reference_limit_m']:g} m); outputs in {work}")
    return missed


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--kinelab", required=True, type=pathlib.Path, help="path of the kinelab binary")
    parser.add_argument("--probe", type=pathlib.Path,
                        help="bench_e2e_probe binary (prints the triangulation kernel's instruction set; "
                             "default: beside --kinelab)")
    parser.add_argument("--work", type=pathlib.Path, help="work folder (default: a temporary one, removed)")
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--idle-start", type=float, default=3.0,
                        help="after each repetition, run kinelab once more after this many seconds idle and "
                             "report its times beside the targets (0: not)")
    parser.add_argument("--frames-a", type=int, default=40000, help="cam_a frames (cam_b: half)")
    parser.add_argument("--variant", choices=("project", "lab", "both"), default="both",
                        help="the project's capture, the lab-like one, or both (default)")
    parser.add_argument("--threads", type=int,
                        help="kinelab --threads N, and OMP/OpenBLAS threads of python (default: all cores)")
    args = parser.parse_args()
    kinelab = args.kinelab.resolve()
    if not os.access(kinelab, os.X_OK):
        raise SystemExit(f"{kinelab} is not an executable kinelab binary")
    if not os.access(TIME, os.X_OK):
        raise SystemExit(f"{TIME} is missing: apt-get install time")
    probe = args.probe or kinelab.parent / "bench_e2e_probe"
    work = args.work or pathlib.Path(tempfile.mkdtemp(prefix="kinelab_e2e_"))
    work.mkdir(parents=True, exist_ok=True)
    capture = work / "capture"
    env = dict(os.environ)
    if args.threads:
        env["OMP_NUM_THREADS"] = env["OPENBLAS_NUM_THREADS"] = str(args.threads)
    try:
        subprocess.run([PYTHON, str(HERE / "make_capture.py"), str(capture), "--frames-a", str(args.frames_a)],
                       check=True)
        params = json.loads((capture / "capture.json").read_text())
        machine = (f"{cpu_model()}, {os.cpu_count()} cores, THP {thp_mode()}, kernel {platform.release()}, "
                   f"triangulation kernel {instruction_set(probe)}; fresh memory: {fresh_memory_cost(probe)}")
        print(f"machine: {machine}", flush=True)
        missed = []
        for name in (("project", "lab") if args.variant == "both" else (args.variant,)):
            missed += run_variant(name, VARIANTS[name], args, kinelab, work, capture, params, env, machine)
        print("targets: all met" if not missed else "targets MISSED:\n  " + "\n  ".join(missed))
    finally:
        if args.work is None:
            shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
