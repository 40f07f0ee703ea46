# SPDX-License-Identifier: Apache-2.0
"""Running POV-Ray 3.7 and Glint on one scene, and reading what each says about its run.

Both are run as whole processes, one after the other (never at once: they would share the cores
and slow each other down), with the wall time measured here and the CPU time of each child from
getrusage. A failure (non-zero exit, a timeout, an image that is not written) is returned as an
error string, never raised: one scene's failure is one row of the report.
"""
import concurrent.futures
import os
import pathlib
import re
import resource
import subprocess
import time

# POV-Ray's statistics (3.7's render frontend, `source/frontend/processrenderoptions.cpp` and
# `renderfrontend.cpp`): counts are printed only when non-zero, times as "H hours M minutes S
# seconds (S.sss seconds)" followed by a line "using N thread(s) with C CPU-seconds total".
_COUNTS = {
    "pixels": r"^Pixels:\s+(\d+)",
    "samples": r"Samples:\s+(\d+)",
    "rays": r"^Rays:\s+(\d+)",
    "max_level": r"Max Level:\s+(\d+)/\d+",
    "shadow": r"^Shadow Ray Tests:\s+(\d+)",
    "reflected": r"^Reflected Rays:\s+(\d+)",
    "total_internal": r"Total Internal:\s+(\d+)",
    "refracted": r"^Refracted Rays:\s+(\d+)",
    "transmitted": r"^Transmitted Rays:\s+(\d+)",
}
_TIME = r"^\s*{}:\s+\d+ hours\s+\d+ minutes\s+\d+ seconds \(([\d.]+) seconds\)\s*\n" \
        r"\s*using (\d+) thread\(s\) with ([\d.]+) CPU-seconds total"
_PHASES = {"parse": "Parse Time", "bounding": "Bounding Time", "photon": "Photon Time",
           "radiosity": "Radiosity Time", "trace": "Trace Time"}


def parse_povray_statistics(text):
    """The counts and phase times of POV-Ray's statistics stream (the +GS file or stderr).

    POV-Ray's "Rays" counts every ray it traced but shadow rays: camera rays and the reflected,
    refracted and transmitted rays they spawned; the camera rays are what is left after taking
    the secondary rays away (the pixel count without antialiasing). "Transmitted" rays pass a
    filter or transmit surface without bending, so Glint counts them as refraction rays too."""
    counts = {}
    for key, pattern in _COUNTS.items():
        m = re.search(pattern, text, re.M)
        counts[key] = int(m.group(1)) if m else 0
    times = {}
    for key, label in _PHASES.items():
        m = re.search(_TIME.format(label), text, re.M)
        if m:
            times[key] = dict(wall_s=float(m.group(1)), threads=int(m.group(2)),
                              cpu_s=float(m.group(3)))
    if not re.search(r"^Rays:", text, re.M) or "trace" not in times:
        return None
    secondary = counts["reflected"] + counts["refracted"] + counts["transmitted"]
    rays = dict(camera=counts["rays"] - secondary, shadow=counts["shadow"],
                reflection=counts["reflected"],
                refraction=counts["refracted"] + counts["transmitted"])
    return dict(counts=counts, times=times, rays=rays)


def povray_messages(stderr):
    """(warnings, error) of POV-Ray's stderr: its warnings are the "... Warning: ..." and
    "... Possible Parse Error: ..." lines with their continuation lines, its fatal error the
    lines from the first other "Parse Error", "Fatal error" or "Error:" on."""
    lines = stderr.splitlines()
    warnings, error = [], None
    for i, line in enumerate(lines):
        if "Warning:" in line or "Possible Parse Error" in line:
            text = line.strip()
            # A message wraps at 80 columns: the indented or lower-case continuation is its own.
            j = i + 1
            while j < len(lines) and lines[j].startswith(" ") and lines[j].strip() \
                    and not lines[j].lstrip().startswith(("File", "Parse", "Possible")):
                text += " " + lines[j].strip()
                j += 1
            warnings.append(text)
        elif error is None and re.search(r"(Parse Error|Fatal error|Error:)", line):
            error = " ".join(ln.strip() for ln in lines[i:i + 4] if ln.strip()
                             and ln.strip() != "Render failed")
    return warnings, error


class Timer:
    """Wall and CPU seconds of the children run inside it."""

    def __enter__(self):
        self.r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
        self.t0 = time.perf_counter()
        return self

    def __exit__(self, *exc):
        self.wall_s = time.perf_counter() - self.t0
        r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
        self.cpu_s = (r1.ru_utime - self.r0.ru_utime) + (r1.ru_stime - self.r0.ru_stime)
        return False


def _run(cmd, cwd, env, timeout):
    """(returncode or None on timeout, stdout + stderr, wall_s, cpu_s)."""
    with Timer() as t:
        try:
            p = subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True,
                               errors="replace", timeout=timeout)
            rc, out = p.returncode, p.stdout + p.stderr
        except subprocess.TimeoutExpired as e:
            # subprocess.run has killed the child and collected what it printed.
            rc = None
            out = "".join(x.decode(errors="replace") if isinstance(x, bytes) else (x or "")
                          for x in (e.stdout, e.stderr))
        except OSError as e:
            # The program could not be started (missing, not executable, or being relinked):
            # that scene's row says so, rather than the run over hundreds of scenes ending.
            rc, out = 127, f"cannot run {cmd[0]}: {e}"
    return rc, out, t.wall_s, t.cpu_s


def povray_version(povray):
    """The version line of POV-Ray's banner, or None when it does not run."""
    try:
        p = subprocess.run([povray, "--version"], capture_output=True, text=True, timeout=30,
                           errors="replace")
    except (OSError, subprocess.TimeoutExpired):
        return None
    m = re.search(r"POV-Ray\D*?(\d+\.\d+[\w.\-]*)", p.stdout + p.stderr)
    return m.group(1) if m else None


def povray_home(work):
    """A HOME holding an empty povray.conf: POV-Ray warns without one, and the user's own could
    change the settings of the runs (the system's I/O restrictions still apply)."""
    home = work / "povray-home"
    conf = home / ".povray" / "3.7" / "povray.conf"
    conf.parent.mkdir(parents=True, exist_ok=True)
    if not conf.exists():
        conf.write_text("")
    return home


def run_povray(povray, scene, out_dir, width, height, threads, timeout, home, extra=()):
    """Renders SCENE into out_dir/pov.exr. POV-Ray runs in out_dir with relative output names:
    it refuses a +GS statistics file that is not, as written, in the image's folder."""
    log, stats = out_dir / "pov.log", out_dir / "pov.stats"
    for p in (out_dir / "pov.exr", stats):
        p.unlink(missing_ok=True)
    cmd = [povray, "-D", "-V", "+FE", f"+W{width}", f"+H{height}", f"+WT{threads}", "-A",
           f"+L{scene.parent}", f"+I{scene}", "+Opov.exr", "+GSpov.stats", *extra]
    env = dict(os.environ, HOME=str(home))
    rc, out, wall, cpu = _run(cmd, out_dir, env, timeout)
    log.write_text(" ".join(cmd) + "\n" + out)
    warnings, error = povray_messages(out)
    rec = dict(command=cmd, returncode=rc, wall_s=wall, cpu_s=cpu, warnings=warnings,
               log=str(log), exr=str(out_dir / "pov.exr"))
    if rc is None:
        rec["error"] = f"POV-Ray timed out after {timeout:g} s"
    elif rc != 0 or not (out_dir / "pov.exr").exists():
        rec["error"] = "POV-Ray: " + (error or f"exit status {rc}, no image (see {log})")
    st = parse_povray_statistics(stats.read_text(errors="replace") if stats.exists() else out)
    if st is None and "error" not in rec:
        rec["error"] = f"POV-Ray printed no render statistics (see {log})"
    if st:
        rec.update(statistics=st["counts"], times=st["times"], rays=st["rays"],
                   trace_s=st["times"]["trace"]["wall_s"],
                   trace_cpu_s=st["times"]["trace"]["cpu_s"])
    return rec


def glint_messages(stderr):
    """(warnings, error) of Glint's stderr: one "...: warning: ..." line per warning, the error
    as the first "error:" line (file:line:col: error: ...) with the lines that follow it."""
    lines = [ln for ln in stderr.splitlines() if ln.strip()]
    warnings = [ln for ln in lines if "warning:" in ln]
    error = None
    for i, ln in enumerate(lines):
        if "error:" in ln:
            error = " ".join(x.strip() for x in lines[i:i + 4] if "warning:" not in x)
            break
    return warnings, error


def run_glint(glint, scene, out_dir, width, height, threads, timeout, extra=()):
    """Renders SCENE into out_dir/glint.exr at one sample per pixel (its centre, as POV-Ray's
    camera rays without antialiasing)."""
    import json
    log, stats = out_dir / "glint.log", out_dir / "glint.stats.json"
    for p in (out_dir / "glint.exr", stats):
        p.unlink(missing_ok=True)
    cmd = [str(glint), "render", str(scene), "--resolution", f"{width}x{height}", "--threads",
           str(threads), "--spp", "1", "-o", str(out_dir / "glint.exr"), "--stats", str(stats),
           "--quiet", *extra]
    rc, out, wall, cpu = _run(cmd, out_dir, None, timeout)
    log.write_text(" ".join(cmd) + "\n" + out)
    warnings, error = glint_messages(out)
    rec = dict(command=cmd, returncode=rc, wall_s=wall, cpu_s=cpu, warnings=warnings,
               log=str(log), exr=str(out_dir / "glint.exr"))
    if rc is None:
        rec["error"] = f"Glint timed out after {timeout:g} s"
    elif rc != 0 or not (out_dir / "glint.exr").exists():
        what = error or (out.strip().splitlines() or [f"exit status {rc}"])[-1]
        rec["error"] = f"Glint (exit status {rc}): {what}"
    if stats.exists() and "error" not in rec:
        st = json.loads(stats.read_text())
        rec.update(statistics=st, rays={k: st["rays"][k] for k in
                                        ("camera", "shadow", "reflection", "refraction")},
                   trace_s=st["render_seconds"], trace_cpu_s=st["render_cpu_seconds"],
                   bvh_build_s=st["bvh_build_seconds"], parse_s=st["parse_seconds"])
    elif "error" not in rec:
        rec["error"] = f"Glint wrote no statistics (see {log})"
    return rec


def scene_list(args):
    """The .pov files named, a folder standing for every .pov file under it (symbolic links
    followed: Debian's scenes/ folder is one), sorted."""
    out = []
    for a in args:
        p = pathlib.Path(a)
        if p.is_dir():
            found = []
            for root, _dirs, files in os.walk(p.resolve(), followlinks=True):
                found += [pathlib.Path(root) / f for f in files if f.lower().endswith(".pov")]
            out += sorted(found)
        else:
            out.append(p.resolve())
    return out


def reads_cleanly(glint, scene, timeout):
    """Whether `glint info SCENE`, run in the scene's folder (where its #includes are found),
    exits 0 without a "warning:" line: the scene uses only what Glint imports."""
    rc, out, _wall, _cpu = _run([str(glint), "info", str(scene)], scene.parent, None, timeout)
    return rc == 0 and not any("warning:" in ln for ln in out.splitlines())


def clean_scenes(glint, scenes, timeout):
    """The scenes that reads_cleanly keeps, in their order. The imports run a few at a time (one
    per core): they only parse, and the renders are timed later, alone."""
    with concurrent.futures.ThreadPoolExecutor(max_workers=os.cpu_count() or 1) as pool:
        keep = list(pool.map(lambda s: reads_cleanly(glint, s, timeout), scenes))
    return [s for s, k in zip(scenes, keep) if k]
