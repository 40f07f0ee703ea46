#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""ctest cases of tools/glint-farm (tests/CMakeLists.txt registers one test per case):

    test_farm.py CASE GLINT EXR_EQUAL WORKDIR

  kill_worker  a local cluster of 3 worker processes renders a 64x48 path-traced frame as 2x2
               tiles x 3 sample ranges; one worker is SIGKILLed while its glint is rendering.
               The merged image equals a single-process render of the same scene and seed in
               every bit of every channel (EXR_EQUAL); the killed job was started twice (its
               first attempt has no exit line in its log, jobs.csv gives it 2 attempts, the
               second on another worker), the killed worker's glint died with it before it
               wrote anything, every job has one jobs.csv line with exit 0, parts/ holds
               exactly the 12 finished parts, and the progress bar reached 100% of the frame
  give_up      with --retries 0 a job whose worker is SIGKILLed mid-render is given up: the
               farm exits 1 within a minute, naming the job and its logs, the other jobs are
               cancelled, and an existing OUT is untouched
  input_error  a job whose glint refuses its input (adaptive sampling cut into sample ranges:
               exit 2 on the worker, after `glint info` accepted the scene) fails the farm with
               exit 2 and glint's message, no job is run twice, and an existing OUT is untouched
  ship         --ship: a scene whose mesh sits in its folder is rendered from the copy each
               worker unpacked (every job's command names it), the parts and logs come back to
               the work directory, and the image equals a single render bit for bit
  bad_input    the farm's own checks, before any cluster or Python environment: a missing
               scene, --tiles 0x2, more tiles than pixels, more sample chunks than spp, a scene
               with a misspelt key (glint's file:line error), -o not .exr: each one error line
               and exit 2, no OUT and no work directory written
Exit status 77 (ctest's SKIP_RETURN_CODE) with a SKIPPED line when the farm's Python environment
(Dask from PyPI) cannot be set up.
"""
import csv
import json
import os
import pathlib
import re
import shutil
import signal
import subprocess
import sys
import time

from tool_check import check, failures, skip  # tests/tools/tool_check.py

ROOT = pathlib.Path(__file__).resolve().parents[2]
FARM = ROOT / "tools" / "glint-farm"

SCENE = {
    "integrator": {"type": "path", "max_depth": 4},
    # 288 spp: each job takes about a second on one core, long enough to be killed mid-way.
    "render": {"resolution": [64, 48], "spp": 288, "filter": "gaussian", "seed": 3},
    "output": {"type": "oiio", "half": False, "aovs": ["albedo", "normal", "depth", "spp"]},
    "camera": {"type": "perspective", "position": [0, 2, 4], "look_at": [0, 0.4, 0], "fov": 45},
    "materials": [
        {"name": "glass", "type": "classic", "transmission": 0.9, "ior": 1.5, "fresnel": True},
        {"name": "floor", "type": "classic", "pigment": [0.8, 0.7, 0.5]}],
    "lights": [{"type": "point", "position": [3, 5, 4]}],
    "shapes": [
        {"type": "sphere", "material": "glass", "center": [0, 0.6, 0], "radius": 0.6},
        {"type": "plane", "material": "floor"}],
}


def farm_env():
    env = dict(os.environ)
    env.pop("GLINT_FARM_IN_VENV", None)
    env.pop("GLINT_FARM_NO_VENV", None)
    return env


def farm(*args, **kw):
    return subprocess.run([sys.executable, str(FARM), *map(str, args)], env=farm_env(),
                          capture_output=True, text=True, **kw)


def ensure_environment():
    p = farm("setup")
    print(p.stderr, end="", flush=True)
    if p.returncode == 4:
        skip("the farm's Python environment (dask[distributed] from PyPI) cannot be set up")
    if p.returncode != 0:
        sys.exit(f"tools/glint-farm setup failed with status {p.returncode}")


def write_scene(work, name, scene):
    path = work / name
    path.write_text(json.dumps(scene, indent=1))
    return path


def alive(pid):
    """Whether process `pid` exists and is not a zombie."""
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


def wait_for_victim(work, deadline):
    """An attempt whose glint is rendering (started, alive, its part not written): its marker."""
    attempts = work / "attempts"
    while time.monotonic() < deadline:
        for f in sorted(attempts.glob("*.1")) if attempts.is_dir() else []:
            try:
                marker = json.loads(f.read_text())
            except ValueError:
                continue  # being written
            job = marker["job"]
            try:
                log = (work / "logs" / f"{job}.log").read_text()
            except OSError:
                continue  # the marker comes before the log: not started yet
            pids = [int(ln.split()[-1]) for ln in log.splitlines() if ln.startswith("glint pid ")]
            if pids and alive(pids[0]) and not (work / "parts" / f"{job}.state").exists():
                marker["glint_pid"] = pids[0]
                return marker
        time.sleep(0.02)
    return None


def stop_farm(proc):
    """A farm the test leaves (a failed check, an exception) is stopped as a user would stop it,
    then killed: a farm left running would hold the cores through the next case."""
    if proc.poll() is not None:
        return
    proc.send_signal(signal.SIGINT)
    try:
        proc.wait(timeout=30)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.wait()


def case_kill_worker(glint, exr_equal, work):
    ensure_environment()
    scene = write_scene(work, "s.json", SCENE)
    ref = subprocess.run([glint, "render", scene, "-q", "-o", work / "ref.exr", "--threads", "2"],
                         capture_output=True, text=True)
    check(ref.returncode == 0, f"single-process reference render (status {ref.returncode})")
    farm_dir = work / "farm"
    stderr = open(work / "farm.stderr", "w+")
    proc = subprocess.Popen(
        [sys.executable, FARM, "render", scene, "-o", work / "out.exr", "--tiles", "2x2",
         "--sample-chunks", "3", "--workers", "3", "--threads-per-job", "1", "--glint", glint,
         "--work-dir", farm_dir, "--retries", "2"], env=farm_env(), stderr=stderr, text=True)
    try:
        victim = wait_for_victim(farm_dir, time.monotonic() + 120)
        check(victim is not None, "a job's glint was seen rendering")
        if victim:
            # Let it render a little: the kill lands in the middle of the job, not at its start.
            time.sleep(0.3)
            mid_job = alive(victim["glint_pid"]) and not (
                farm_dir / "parts" / f"{victim['job']}.state").exists()
            os.kill(victim["pid"], signal.SIGKILL)
            print(f"killed worker {victim['worker']} (pid {victim['pid']}) during job "
                  f"{victim['job']} (glint pid {victim['glint_pid']})", flush=True)
            check(mid_job, "the worker was killed while its job's glint was still rendering")
            end = time.monotonic() + 10
            while alive(victim["glint_pid"]) and time.monotonic() < end:
                time.sleep(0.05)
            # A glint left running would finish its render and write its hidden part and image.
            leftovers = list((farm_dir / "parts").glob(f".{victim['job']}.attempt1.*"))
            check(not alive(victim["glint_pid"]) and not leftovers,
                  f"the killed worker's glint died with it, unfinished (left {leftovers})")
        try:
            status = proc.wait(timeout=240)
        except subprocess.TimeoutExpired:
            proc.kill()
            status = proc.wait()
        stderr.seek(0)
        log = stderr.read()
        print(log, end="", flush=True)
        check(status == 0, f"the farm finished (status {status})")
        if status != 0 or not victim:
            return
        eq = subprocess.run([exr_equal, work / "ref.exr", work / "out.exr"], capture_output=True,
                            text=True)
        print(eq.stdout + eq.stderr, end="", flush=True)
        check(eq.returncode == 0, "the merged image equals the single-process render, bit for bit")

        with open(farm_dir / "jobs.csv") as f:
            rows = list(csv.DictReader(f))
        names = sorted(r["job"] for r in rows)
        check(len(rows) == 12 and len(set(names)) == 12, f"jobs.csv has 12 jobs ({len(rows)} rows)")
        check(all(r["exit_code"] == "0" and float(r["seconds"]) > 0 for r in rows),
              "every job exited 0 and has its time")
        killed = [r for r in rows if r["job"] == victim["job"]]
        check(len(killed) == 1 and killed[0]["attempts"] == "2",
              f"jobs.csv gives the killed job 2 attempts ({killed and killed[0]['attempts']})")
        check(bool(killed) and killed[0]["worker"] != victim["worker"],
              "the killed job finished on another worker")
        check(all(r["attempts"] == "1" for r in rows if r["job"] != victim["job"]),
              "no other job was run twice")
        job_log = (farm_dir / "logs" / f"{victim['job']}.log").read_text()
        first = job_log.split("== attempt 2 ")[0]
        check("== attempt 1 " in first and "exit status" not in first,
              "the killed attempt never ended (no exit line in its log)")
        check("== attempt 2: exit status 0" in job_log, "the second attempt finished")
        parts = sorted(p.name for p in (farm_dir / "parts").iterdir())
        check(parts == sorted(f"{n}.state" for n in names),
              f"parts/ holds exactly the finished parts, no leftovers ({len(parts)} files)")
        check("100.0% of the frame, 12/12 jobs" in log, "the progress bar reached the whole frame")
    finally:
        stop_farm(proc)


def case_give_up(glint, exr_equal, work):
    ensure_environment()
    scene = write_scene(work, "s.json", SCENE)
    out = work / "out.exr"
    out.write_bytes(b"an earlier image")
    farm_dir = work / "farm"
    stderr = open(work / "farm.stderr", "w+")
    proc = subprocess.Popen(
        [sys.executable, FARM, "render", scene, "-o", out, "--tiles", "2x2", "--sample-chunks",
         "3", "--workers", "2", "--threads-per-job", "1", "--glint", glint, "--work-dir",
         farm_dir, "--retries", "0"], env=farm_env(), stderr=stderr, text=True)
    try:
        victim = wait_for_victim(farm_dir, time.monotonic() + 120)
        check(victim is not None, "a job's glint was seen rendering")
        if not victim:
            return
        os.kill(victim["pid"], signal.SIGKILL)
        print(f"killed worker {victim['worker']} (pid {victim['pid']}) during job "
              f"{victim['job']}", flush=True)
        killed_at = time.monotonic()
        try:
            status = proc.wait(timeout=120)
        except subprocess.TimeoutExpired:
            proc.kill()
            status = proc.wait()
        waited = time.monotonic() - killed_at
        stderr.seek(0)
        log = stderr.read()
        print(log, end="", flush=True)
        check(status == 1, f"the farm gives up with exit 1 (status {status})")
        check(waited < 60, f"it gave up within a minute of the kill ({waited:.1f} s)")
        check(f"job {victim['job']}: its worker died 1 times" in log,
              "the error names the job that was given up")
        check(str(farm_dir / "logs") in log, "the error points at the jobs' logs")
        rows = []
        if (farm_dir / "jobs.csv").exists():
            with open(farm_dir / "jobs.csv") as f:
                rows = list(csv.DictReader(f))
        check(len(rows) < 12, f"the jobs left were not all run ({len(rows)} of 12 finished)")
        check(out.read_bytes() == b"an earlier image", "the existing OUT is untouched")
    finally:
        stop_farm(proc)


def case_input_error(glint, exr_equal, work):
    ensure_environment()
    adaptive = json.loads(json.dumps(SCENE))
    adaptive["render"].update(spp=16, noise_target=0.05)
    scene = write_scene(work, "adaptive.json", adaptive)
    out = work / "out.exr"
    out.write_bytes(b"an earlier image")
    p = farm("render", scene, "-o", out, "--tiles", "2x1", "--sample-chunks", "2", "--workers",
             "2", "--threads-per-job", "1", "--glint", glint, "--work-dir", work / "farm",
             "--retries", "3", timeout=240)
    print(p.stderr, end="", flush=True)
    check(p.returncode == 2, f"the farm exits 2 on the job's bad input (status {p.returncode})")
    check("a sample range cannot be rendered with adaptive sampling" in p.stderr,
          "glint's error is shown")
    markers = sorted(f.name for f in (work / "farm" / "attempts").iterdir())
    check(bool(markers) and all(m.endswith(".1") for m in markers),
          f"no job was retried ({markers})")
    check(out.read_bytes() == b"an earlier image", "the existing OUT is untouched")


def case_ship(glint, exr_equal, work):
    ensure_environment()
    shot = work / "shot"
    (shot / "geo").mkdir(parents=True)
    # A tetrahedron read from the scene's folder: the jobs can only render it from the copy
    # they were sent.
    (shot / "geo" / "tet.obj").write_text(
        "v 0 0 0\nv 1.2 0 0\nv 0 1.2 0\nv 0 0 1.2\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n")
    scene = json.loads(json.dumps(SCENE))
    scene["render"]["spp"] = 32
    scene["shapes"].append({"type": "mesh", "material": "floor", "file": "geo/tet.obj",
                            "transform": [{"translate": [-1.2, 0, -0.5]}]})
    path = write_scene(shot, "scene.json", scene)
    ref = subprocess.run([glint, "render", path, "-q", "-o", work / "ref.exr"],
                         capture_output=True, text=True)
    check(ref.returncode == 0, f"single-process reference render (status {ref.returncode})")
    p = farm("render", path, "-o", work / "out.exr", "--ship", "--tiles", "2x1",
             "--sample-chunks", "2", "--workers", "2", "--threads-per-job", "1", "--glint",
             glint, "--work-dir", work / "farm", timeout=240)
    print(p.stderr, end="", flush=True)
    check(p.returncode == 0, f"the shipped farm finished (status {p.returncode})")
    if p.returncode != 0:
        return
    check("shipping " + str(shot) in p.stderr, "the scene's folder was shipped")
    eq = subprocess.run([exr_equal, work / "ref.exr", work / "out.exr"], capture_output=True,
                        text=True)
    print(eq.stdout + eq.stderr, end="", flush=True)
    check(eq.returncode == 0, "the merged image equals the single-process render, bit for bit")
    logs = sorted((work / "farm" / "logs").glob("*.log"))
    commands = [ln for f in logs for ln in f.read_text().splitlines() if ln.startswith("$ ")]
    check(len(logs) == 4 and len(commands) == 4, f"4 job logs came back ({len(logs)})")
    check(all(f" {path} " not in c and "/glint-farm/" in c and "/scene/scene.json " in c
              for c in commands), "every job rendered the copy unpacked on its worker")
    with open(work / "farm" / "jobs.csv") as f:
        rows = list(csv.DictReader(f))
    check(len(rows) == 4 and all(r["exit_code"] == "0" and r["attempts"] == "1" for r in rows),
          "jobs.csv: 4 jobs, each one attempt, exit 0")
    parts = sorted(q.name for q in (work / "farm" / "parts").iterdir())
    check(parts == sorted(f"{r['job']}.state" for r in rows), "the parts came back to parts/")


def case_bad_input(glint, exr_equal, work):
    scene = write_scene(work, "s.json", SCENE)
    bad = json.loads(json.dumps(SCENE))
    bad["render"]["sppp"] = bad["render"].pop("spp")
    misspelt = write_scene(work, "misspelt.json", bad)
    out = work / "out.exr"
    common = ["--glint", glint, "--work-dir", work / "farm"]
    cases = [
        ("a missing scene", [work / "none.json", "-o", out], "none.json: error: no such scene"),
        ("--tiles 0x2", [scene, "-o", out, "--tiles", "0x2"], "--tiles needs NxM"),
        ("more tiles than pixels", [scene, "-o", out, "--tiles", "65x1"],
         "more tiles than the frame's 64x48 pixels"),
        ("more sample chunks than spp", [scene, "-o", out, "--sample-chunks", "289"],
         "more than the frame's 288 spp"),
        ("a misspelt key", [misspelt, "-o", out], r"misspelt\.json:[0-9]+:[0-9]+: error: .*sppp"),
        ("-o not an EXR", [scene, "-o", work / "out.png"], r"-o needs an \.exr file"),
    ]
    for what, args, message in cases:
        p = farm("render", *args, *common, timeout=60)
        errors = [ln for ln in p.stderr.splitlines() if "error" in ln]
        check(p.returncode == 2 and re.search(message, p.stderr) and len(errors) == 1,
              f"{what}: exit 2 and one error line matching '{message}' "
              f"(status {p.returncode}: {p.stderr.strip()})")
    check(not out.exists() and not (work / "farm").exists(),
          "no output and no work directory were written")
    # A folder the farm did not make is never used as its work directory: it would clear the
    # folder's logs/ and parts/.
    foreign = work / "mine"
    (foreign / "logs").mkdir(parents=True)
    (foreign / "logs" / "keep.txt").write_text("the user's")
    p = farm("render", scene, "-o", out, "--glint", glint, "--work-dir", foreign, timeout=60)
    check(p.returncode == 2 and "a folder the farm did not make" in p.stderr and
          (foreign / "logs" / "keep.txt").exists() and not (foreign / ".glint-farm").exists(),
          f"a foreign --work-dir is refused and left as it was (status {p.returncode}: "
          f"{p.stderr.strip()})")


def main():
    if len(sys.argv) != 5 or sys.argv[1] not in ("kill_worker", "give_up", "input_error",
                                                 "ship", "bad_input"):
        sys.exit(__doc__)
    case, glint, exr_equal, work = sys.argv[1], *map(pathlib.Path, sys.argv[2:])
    work = work / case
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    globals()[f"case_{case}"](glint, exr_equal, work)
    if failures:
        print(f"{len(failures)} check(s) failed", flush=True)
        sys.exit(1)
    print("all checks passed", flush=True)


if __name__ == "__main__":
    main()
