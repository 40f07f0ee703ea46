# SPDX-License-Identifier: Apache-2.0
"""The farm's client: the cluster, the jobs on it, their files, the progress bar."""
import csv
import json
import os
import pathlib
import re
import shutil
import sys
import time

import farm_worker
from farm_common import FarmError, fail, say
from farm_worker import GLINT_INPUT_ERROR, claim_attempt, run_job


# A work directory the farm made holds this file; the farm clears only such a directory's
# parts, logs and attempts, never those of a folder it did not make (--work-dir . or ~).
WORK_MARKER = ".glint-farm"


def check_work_dir(path):
    work = pathlib.Path(path)
    if work.exists() and not work.is_dir():
        raise FarmError(f"--work-dir {work}: not a folder")
    if work.is_dir() and not (work / WORK_MARKER).exists() and any(work.iterdir()):
        raise FarmError(f"--work-dir {work}: a folder the farm did not make, and not empty; "
                        "name a new or empty one (the farm clears its parts/, logs/ and "
                        "attempts/ folders)")


def prepare_work_dir(a, jobs):
    work = pathlib.Path(a.work_dir)
    check_work_dir(work)
    work.mkdir(parents=True, exist_ok=True)
    (work / WORK_MARKER).touch()
    for sub in ("parts", "logs", "attempts"):
        d = work / sub
        if sub != "parts" or not a.reuse_parts:
            shutil.rmtree(d, ignore_errors=True)
        d.mkdir(parents=True, exist_ok=True)
    done = {j["name"] for j in jobs if (work / "parts" / f"{j['name']}.state").exists()}
    return done


def glint_progress(log_path):
    """The share of a running job glint has reported in its log (its last progress line)."""
    try:
        with open(log_path, "rb") as f:
            f.seek(0, os.SEEK_END)
            f.seek(max(0, f.tell() - 4096))
            tail = f.read().decode(errors="replace")
    except OSError:
        return 0.0
    hits = re.findall(r"glint: render [0-9]+% \(([0-9]+)/([0-9]+) tiles\)", tail)
    if not hits or "== attempt" in tail.rsplit("glint: render", 1)[-1]:
        return 0.0
    done, total = map(int, hits[-1])
    return done / total if total else 0.0


class Bar:
    """One bar over the whole frame, pixels x samples: the finished jobs, plus what the running
    ones' glint has reported. Redrawn in place on a terminal, a line every few seconds
    otherwise."""

    def __init__(self, total):
        self.total, self.start, self.last = total, time.monotonic(), -1e9
        self.tty = sys.stderr.isatty()

    def show(self, done, jobs_done, jobs, running, retried, final=False):
        now = time.monotonic()
        if not final and now - self.last < (0.2 if self.tty else 5):
            return
        self.last = now
        f = min(1.0, done / self.total)
        elapsed = now - self.start
        eta = elapsed * (1 - f) / f if f > 0 else 0
        line = (f"{f * 100:5.1f}% of the frame, {jobs_done}/{jobs} jobs, {running} running, "
                f"{retried} retried, {elapsed:.1f}s elapsed, ETA {eta:.1f}s")
        if self.tty:
            bar = "#" * int(f * 30)
            sys.stderr.write(f"\r[{bar:<30}] {line} " + ("\n" if final else ""))
        else:
            sys.stderr.write(f"glint-farm: {line}\n")
        sys.stderr.flush()


def start_client(a):
    import cloudpickle
    import dask
    from distributed import Client, LocalCluster
    # By value, as if __main__ defined it: a cluster's workers do not have tools/ on their path.
    cloudpickle.register_pickle_by_value(farm_worker)
    # A worker that dies mid-job makes its job "suspicious"; past allowed-failures deaths the job
    # is given up with KilledWorker. (On a running scheduler this is the scheduler's own
    # setting: README "Distributed renders".)
    dask.config.set({"distributed.scheduler.allowed-failures": a.retries})
    if a.scheduler:
        return Client(a.scheduler), None
    n = a.workers or os.cpu_count() or 1
    cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True,
                           dashboard_address=None,
                           local_directory=str(pathlib.Path(a.work_dir) / "dask"))
    return Client(cluster), cluster


# The shipped scene folder is held in memory by the client and by every worker that runs a job:
# past this a shared directory is the way.
SHIP_LIMIT = 512 << 20


def pack_scene_folder(a):
    """The scene file's folder as a gzipped tar (--ship)."""
    import io
    import tarfile
    folder = pathlib.Path(a.scene).parent
    # The farm's own files are no asset: its work directory (OUT.farm beside OUT by default,
    # which may well lie in the scene's folder, with earlier runs' parts) and the output.
    skip = {pathlib.Path(a.work_dir).resolve(), pathlib.Path(a.output).resolve()}

    def kept(path):
        p = path.resolve()
        return not any(p == s or s in p.parents for s in skip)

    files = [f for f in folder.rglob("*") if f.is_file() and kept(f)]
    size = sum(f.stat().st_size for f in files)
    if size > SHIP_LIMIT:
        raise FarmError(f"--ship: {folder} holds {size / 2**20:.0f} MiB, more than the "
                        f"{SHIP_LIMIT >> 20} MiB a job may carry; put it on a shared directory")
    buf = io.BytesIO()
    with tarfile.open(fileobj=buf, mode="w:gz") as tar:
        tar.add(folder, arcname=".",
                filter=lambda info: info if kept(folder / info.name) else None)
    say(f"shipping {folder} ({size / 2**20:.1f} MiB, {buf.tell() / 2**20:.1f} MiB packed)")
    return buf.getvalue()


def record_shipped_attempt(work, info):
    """A shipped job's attempt started on a worker (its event): counted here, where the
    attempts and logs of a shipped render live."""
    n = claim_attempt(work, info["job"], info)
    with open(pathlib.Path(work) / "logs" / f"{info['job']}.log", "a") as log:
        log.write(f"== attempt {n} started on worker {info['worker']} (host {info['host']}, pid "
                  f"{info['pid']})\n")


def store_shipped_result(work, name, r):
    """A shipped job's log and part, as the worker sent them back; the part under a temporary
    name first, as on a worker."""
    with open(pathlib.Path(work) / "logs" / f"{name}.log", "a") as log:
        log.write(r.pop("log", ""))
    part = r.pop("part", None)
    if part is not None:
        tmp = pathlib.Path(work) / "parts" / f".{name}.received"
        tmp.write_bytes(part)
        os.replace(tmp, tmp.with_name(f"{name}.state"))


def write_jobs_csv(path, rows):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["job", "worker", "host", "start", "seconds", "exit_code", "attempts"])
        for r in rows:
            w.writerow([r["job"], r["worker"], r["host"],
                        time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime(r["start"])),
                        f"{r['seconds']:.3f}", r["exit"], r["attempts"]])


class Attempts:
    """What the attempt markers (WORKDIR/attempts/JOB.N) say: how often each job was started,
    and on which worker its latest attempt runs."""

    def __init__(self, work):
        self.dir = pathlib.Path(work) / "attempts"
        self.markers = {}  # job -> (attempt, marker)

    def refresh(self):
        latest = {}
        for f in os.listdir(self.dir):
            job, _, n = f.rpartition(".")
            if not job or not n.isdigit():  # not a marker (an NFS .nfsXXXX file, say)
                continue
            latest[job] = max(latest.get(job, 0), int(n))
        for job, n in latest.items():
            if self.markers.get(job, (0,))[0] != n:
                try:
                    self.markers[job] = (n, json.loads((self.dir / f"{job}.{n}").read_text()))
                except (OSError, ValueError):  # being written: read again next time
                    pass

    def count(self, job):
        return self.markers.get(job, (0, None))[0]

    def worker(self, job):
        return self.markers.get(job, (0, {}))[1].get("worker")


def run_farm(a, jobs, glint_args):
    """Runs `jobs` on the cluster `a` names, each `glint render` with `glint_args`; their
    jobs.csv rows."""
    from distributed.scheduler import KilledWorker
    work = pathlib.Path(a.work_dir)
    reused = prepare_work_dir(a, jobs)
    threads = a.threads_per_job
    if threads is None and not a.scheduler:
        threads = max(1, (os.cpu_count() or 1) // (a.workers or os.cpu_count() or 1))
    args = glint_args + (["--threads", str(threads)] if threads else [])
    run = f"{os.getpid()}-{time.time_ns()}"
    specs = [dict(j, glint=a.glint, scene=a.scene, scene_name=pathlib.Path(a.scene).name,
                  work_dir=str(work), args=args, run=run)
             for j in jobs if j["name"] not in reused]
    archive = pack_scene_folder(a) if a.ship else None
    total = sum(j["weight"] for j in jobs)
    done_weight = sum(j["weight"] for j in jobs if j["name"] in reused)
    if reused:
        say(f"reusing {len(reused)} finished parts of {work / 'parts'}")
    client, cluster = start_client(a)
    rows = []
    try:
        shipped = None
        if archive is not None:
            # Once to the cluster; each worker fetches it once, for all its jobs.
            shipped = client.scatter(archive, hash=False)
            client.subscribe_topic("glint-farm-attempt",
                                   lambda event: record_shipped_attempt(work, event[1]))
        pending = {client.submit(run_job, s, shipped, key=f"glint-farm-{s['name']}-{run}",
                                 retries=a.retries, pure=False): s for s in specs}
        say(f"{len(jobs)} jobs ({a.columns}x{a.rows} tiles x "
            f"{len(jobs) // (a.columns * a.rows)} sample ranges) on "
            f"{len(client.scheduler_info()['workers'])} workers; logs in {work / 'logs'}")
        bar = Bar(total)
        attempts = Attempts(work)
        alive, alive_at = set(), -1e9
        while pending:
            attempts.refresh()
            for fut in [f for f in pending if f.done()]:
                spec = pending.pop(fut)
                try:
                    r = fut.result()
                except KilledWorker:
                    raise SystemExit(fail(f"job {spec['name']}: its worker died "
                                          f"{a.retries + 1} times; see {work / 'logs'}"))
                except Exception as e:  # JobFailed after its retries, as the worker raised it
                    raise SystemExit(fail(str(e)))
                if archive is not None:
                    store_shipped_result(work, spec["name"], r)
                if r["exit"] == GLINT_INPUT_ERROR:
                    log = (work / "logs" / f"{spec['name']}.log").read_text()
                    errors = [ln for ln in log.splitlines() if "error" in ln]
                    raise FarmError("\n".join(errors[-3:]) or f"job {spec['name']}: bad input")
                attempts.refresh()
                # At least the one that finished: a shipped job's start event may come after it.
                r["attempts"] = max(1, attempts.count(spec["name"]))
                rows.append(r)
                done_weight += spec["weight"]
                write_jobs_csv(work / "jobs.csv", rows)
            # A job runs when its latest attempt's worker is alive: a killed worker's job waits
            # for the scheduler to hand it to another.
            if time.monotonic() - alive_at > 1:  # a round trip to the scheduler: not too often
                alive, alive_at = set(client.scheduler_info()["workers"]), time.monotonic()
            running = [s for s in pending.values() if attempts.worker(s["name"]) in alive]
            partial = sum(s["weight"] * glint_progress(work / "logs" / f"{s['name']}.log")
                          for s in running)
            retried = sum(1 for r in rows if r["attempts"] > 1)
            bar.show(done_weight + partial, len(jobs) - len(pending), len(jobs),
                     len(running), retried, final=not pending)
            if pending:
                time.sleep(0.2)
    finally:
        # Interrupted or failed: the jobs not yet run are dropped (on a remote scheduler a job
        # already running renders on to its end; a local cluster's close stops its glint).
        if pending:
            client.cancel(list(pending))
        client.close()
        if cluster:
            cluster.close()
    return rows
