# SPDX-License-Identifier: Apache-2.0
"""What runs on a worker: one job, `glint render --crop --samples` in a subprocess.

The client registers this module with cloudpickle to travel by value, so a worker needs Dask and
glint, not this checkout's tools/: nothing here may import another module of glint_farm_lib.
"""
import json
import os
import pathlib
import shutil
import signal
import socket
import subprocess
import time

# glint render's exit status for bad input (README "Command line").
GLINT_INPUT_ERROR = 2


class JobFailed(Exception):
    """A glint that died or failed for a reason other than bad input: Dask runs it again."""


def claim_attempt(work, name, info):
    """The next attempt number of job `name`, claimed by creating its marker exclusively (two
    workers that start the same job at once get different numbers)."""
    attempts = pathlib.Path(work) / "attempts"
    n = 1
    while True:
        try:
            fd = os.open(attempts / f"{name}.{n}", os.O_CREAT | os.O_EXCL | os.O_WRONLY, 0o644)
        except FileExistsError:
            n += 1
            continue
        with os.fdopen(fd, "w") as f:
            json.dump(dict(info, attempt=n), f)
        return n


def die_with_parent():
    """A preexec_fn that has glint get SIGKILL when the worker that started it dies, so a killed
    worker leaves no render running on behind the scheduler's back (Linux PR_SET_PDEATHSIG).
    libc is looked up here, before the fork: the child of a threaded worker must not import."""
    import ctypes
    prctl = ctypes.CDLL(None, use_errno=True).prctl
    return lambda: prctl(1, signal.SIGKILL)  # 1 = PR_SET_PDEATHSIG


def unpack(archive, into):
    """The shipped scene folder, unpacked once per worker: into a temporary, renamed into place
    (a worker that loses the race uses the winner's)."""
    import io
    import tarfile
    import tempfile
    if into.is_dir():
        return into
    into.parent.mkdir(parents=True, exist_ok=True)
    tmp = pathlib.Path(tempfile.mkdtemp(dir=into.parent, prefix=".unpack-"))
    with tarfile.open(fileobj=io.BytesIO(archive), mode="r:gz") as tar:
        tar.extractall(tmp, filter="data")
    try:
        os.rename(tmp, into)
    except OSError:  # already there
        shutil.rmtree(tmp, ignore_errors=True)
    return into


def run_job(job, archive=None):
    from distributed import get_worker
    try:
        w = get_worker()
        worker = w.address
    except ValueError:
        w, worker = None, "none"
    name = job["name"]
    started = time.time()
    info = {"job": name, "worker": worker, "host": socket.gethostname(), "pid": os.getpid(),
            "start": started}
    if archive is None:
        work, scene = pathlib.Path(job["work_dir"]), job["scene"]
    else:
        # Shipped: the scene folder and this job's files live in the worker's own directory;
        # the client keeps the attempt count (from this event) and gets the part and the log
        # back with the result.
        base = pathlib.Path(w.local_directory if w else "/tmp") / "glint-farm" / job["run"]
        scene = str(unpack(archive, base / "scene") / job["scene_name"])
        work = base / "work"
        for sub in ("parts", "logs", "attempts"):
            (work / sub).mkdir(parents=True, exist_ok=True)
        if w:
            w.log_event("glint-farm-attempt", info)
    attempt = claim_attempt(work, name, info)
    tmp = work / "parts" / f".{name}.attempt{attempt}.state"
    image = work / "parts" / f".{name}.attempt{attempt}.exr"
    part = work / "parts" / f"{name}.state"
    log_path = work / "logs" / f"{name}.log"
    # -o: a scene that names its own output file would otherwise have every job write it.
    cmd = [job["glint"], "render", scene, "--crop", ",".join(map(str, job["crop"])),
           "--samples", "%d:%d" % tuple(job["samples"]), "--checkpoint", str(tmp), "-o",
           str(image), *job["args"]]
    with open(log_path, "a") as log:
        log.write(f"== attempt {attempt} on worker {worker} (host {info['host']}, pid "
                  f"{os.getpid()}) at {time.strftime('%Y-%m-%dT%H:%M:%SZ', time.gmtime())}\n"
                  f"$ {' '.join(cmd)}\n")
        log.flush()
        proc = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT,
                                stdin=subprocess.DEVNULL, preexec_fn=die_with_parent())
        log.write(f"glint pid {proc.pid}\n")
        log.flush()
        code = proc.wait()
        seconds = time.time() - started
        log.write(f"== attempt {attempt}: exit status {code} after {seconds:.2f} s\n")
    image.unlink(missing_ok=True)
    result = dict(info, attempt=attempt, seconds=seconds, exit=code)
    if archive is not None:
        result["log"] = log_path.read_text(errors="replace")
        log_path.unlink()
    if code == 0:
        os.replace(tmp, part)
        if archive is not None:
            result["part"] = part.read_bytes()
            part.unlink()
        return result
    tmp.unlink(missing_ok=True)
    if code == GLINT_INPUT_ERROR:
        # Not an exception: Dask would retry it, and the same scene fails the same way anywhere.
        return result
    where = (f"its log:\n{result['log'][-2000:]}" if archive is not None else
             f"see {log_path}")
    raise JobFailed(f"job {name}: glint exited with status {code} (attempt {attempt}, worker "
                    f"{worker}); {where}")
