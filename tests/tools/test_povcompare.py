#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""ctest cases of tools/povcompare (tests/CMakeLists.txt registers one test per case):

    test_povcompare.py CASE GLINT WORKDIR

  pov        POV-Ray against Glint on tests/data/povcompare/sphere.pov and its hand translation:
             PSNR >= 40 dB, both renderers' camera rays = 320 x 240 and the same shadow rays
             (the parse of both statistics), times and speed-ups consistent, pictures written
  ref        --ref mode on planted differences: Glint's own image is identical (PSNR infinite),
             the image plus 0.01 everywhere gives RMSE 0.01 and PSNR 40 dB to float rounding
  report     three scenes, one that Glint cannot read: report.html in headless Chromium holds
             a row per scene (the error row with Glint's file:line message), and the chart and
             every thumbnail load
  error_row  without POV-Ray (--ref): a Glint scene with a misspelt key and a render past
             --timeout are rows with their errors, the good scene is still compared, exit 1; a
             bad command line is exit 2
  clean      --clean --list: of the test scenes (a folder of them) only those Glint reads without
             a warning are listed (sphere.pov and mirror.pov, not fog.pov's warning nor
             typo.pov's error), one a line, with no POV-Ray or Python environment needed
  metrics    the metrics on synthetic images (in the tool's Python environment): a 0.01 offset
             is 40 dB, over-range values clip to 1 before the difference, non-finite values are
             counted and zeroed, an 8-bit PNG reference is sRGB-decoded, POV-Ray's statistics
             with secondary rays give the camera rays
Exit status 77 (ctest's SKIP_RETURN_CODE) with a SKIPPED line when what a case needs is missing:
POV-Ray, Chromium, or the tool's Python environment (PyPI out of reach).
"""
import json
import math
import os
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile

from tool_check import check, failures, skip  # tests/tools/tool_check.py

ROOT = pathlib.Path(__file__).resolve().parents[2]
TOOL = ROOT / "tools" / "povcompare"
DATA = ROOT / "tests" / "data" / "povcompare"


def tool(glint, *args):
    env = dict(os.environ, GLINT=str(glint))
    env.pop("POVCOMPARE_IN_VENV", None)
    p = subprocess.run([sys.executable, str(TOOL), *map(str, args)], env=env,
                       capture_output=True, text=True)
    print(p.stdout + p.stderr, flush=True)
    return p


def png_size(path):
    """(width, height) from a PNG's IHDR chunk."""
    b = pathlib.Path(path).read_bytes()[:24]
    if b[:8] != b"\x89PNG\r\n\x1a\n":
        return None
    return int.from_bytes(b[16:20], "big"), int.from_bytes(b[20:24], "big")


def need_venv(glint):
    if tool(glint, "--setup").returncode != 0:
        skip("tools/povcompare could not create build/povcompare-venv (numpy, matplotlib, "
             "OpenEXR, flip-evaluator from PyPI)")


def need_povray():
    if not (os.environ.get("POVRAY") or shutil.which("povray")):
        skip("POV-Ray is not installed (apt-get install povray povray-includes)")


def summary(out):
    return json.loads((out / "summary.json").read_text())


def case_pov(glint, work):
    need_povray()
    need_venv(glint)
    out = work / "pov"
    p = tool(glint, DATA / "sphere.pov", "--glint-scene", DATA / "sphere.json", "--threads", 2,
             "--repeat", 2, "--out", out)
    check(p.returncode == 0, f"exit status 0 (got {p.returncode})")
    row = summary(out)["scenes"][0]
    m = row["metrics"]
    check(m is not None and (m["identical"] or m["psnr_db"] >= 40),
          f"PSNR >= 40 dB against POV-Ray (got {m and m['psnr_db']})")
    check(m is not None and m["flip"] < 0.01, f"FLIP < 0.01 (got {m and m['flip']})")
    rays = row.get("rays", {})
    for side in ("povray", "glint"):
        check(rays.get(side, {}).get("camera") == 320 * 240,
              f"{side} camera rays = 320 x 240 (got {rays.get(side)})")
    check(rays["povray"]["shadow"] > 0 and rays["povray"]["shadow"] == rays["glint"]["shadow"],
          f"the same shadow rays ({rays['povray']['shadow']}, {rays['glint']['shadow']})")
    t = row["times"]
    for side in ("povray", "glint"):
        check(t[side]["runs"] == 2, f"{side} ran twice (--repeat 2)")
        check(0 < t[side]["trace_s"] < t[side]["process_wall_s"],
              f"{side}: 0 < trace {t[side]['trace_s']} < whole process "
              f"{t[side]['process_wall_s']}")
    check(math.isclose(t["speedup_process"],
                       t["povray"]["process_wall_s"] / t["glint"]["process_wall_s"]) and
          math.isclose(t["speedup_trace"], t["povray"]["trace_s"] / t["glint"]["trace_s"]),
          "speed-ups are POV-Ray time / Glint time")
    d = out / row["folder"]
    for f in ("ref.png", "glint.png", "diff.png", "flip.png"):
        check(png_size(d / f) == (320, 240), f"{f} is 320x240 (got {png_size(d / f)})")
    sbs = png_size(d / "side-by-side.png")
    check(sbs is not None and sbs[0] >= 3 * 320, f"side-by-side.png holds three images ({sbs})")
    check(not (out / "report.html").exists(), "no report.html for one scene")
    csv_lines = (out / "summary.csv").read_text().splitlines()
    check(len(csv_lines) == 2 and csv_lines[1].startswith("sphere,"), "summary.csv: one row")


def planted_bounds(offset):
    """The RMSE and PSNR interval of a planted float32 offset: each difference fl(g + offset) - g
    of a g in [0, 1 - offset] is the offset within a half float32 spacing below 1, 2^-25, plus
    the rounding of the offset itself (under 2^-30 for 0.01)."""
    e = 2.0 ** -25 + 2.0 ** -30
    return (offset - e, offset + e), (-20 * math.log10(offset + e), -20 * math.log10(offset - e))


def case_ref(glint, work):
    need_venv(glint)
    out = work / "ref"
    out.mkdir(parents=True, exist_ok=True)
    g = out / "glint-own.exr"
    r = subprocess.run([str(glint), "render", str(DATA / "sphere.json"), "--resolution",
                        "320x240", "--spp", "1", "-o", str(g), "--quiet"])
    check(r.returncode == 0 and g.exists(), "glint renders sphere.json")
    plus = out / "plus-0.01.exr"
    r = subprocess.run(["oiiotool", str(g), "--ch", "R,G,B", "--addc", "0.01", "-d", "float",
                        "-o", str(plus)])
    check(r.returncode == 0, "oiiotool plants the offset")
    p = tool(glint, DATA / "sphere.pov", DATA / "sphere.pov", "--glint-scene",
             DATA / "sphere.json", "--glint-scene", DATA / "sphere.json", "--ref", g, "--ref",
             plus, "--out", out / "cmp")
    check(p.returncode == 0, f"exit status 0 (got {p.returncode})")
    same, planted = summary(out / "cmp")["scenes"]
    check(same["metrics"]["identical"] and same["metrics"]["psnr_db"] is None and
          same["metrics"]["rmse"] == 0, "against its own image: identical, PSNR infinite")
    (rlo, rhi), (plo, phi) = planted_bounds(0.01)
    m = planted["metrics"]
    check(rlo <= m["rmse"] <= rhi, f"RMSE of +0.01 in [{rlo}, {rhi}] (got {m['rmse']})")
    check(plo <= m["psnr_db"] <= phi, f"PSNR of +0.01 in [{plo}, {phi}] dB (got {m['psnr_db']})")
    check(rlo <= m["max_abs_diff"] <= rhi, f"largest difference 0.01 (got {m['max_abs_diff']})")
    check("times" in planted and "povray" not in planted["times"] and
          planted["times"].get("speedup_process") is None, "--ref: Glint timed alone")


def chromium():
    for name in (os.environ.get("CHROMIUM"), "chromium", "chromium-browser", "google-chrome"):
        if name and shutil.which(name):
            return shutil.which(name)
    return None


def case_report(glint, work):
    need_povray()
    browser = chromium()
    if not browser:
        skip("Chromium is not installed (the report test loads report.html in it headless)")
    need_venv(glint)
    out = work / "report"
    p = tool(glint, DATA / "sphere.pov", DATA / "mirror.pov", DATA / "sphere.pov",
             "--glint-scene", DATA / "sphere.json", "--glint-scene", DATA / "mirror.json",
             "--glint-scene", DATA / "broken.json", "--threads", 2, "--out", out)
    check(p.returncode == 1, f"exit status 1: one scene failed (got {p.returncode})")
    check((out / "psnr-vs-speedup.png").exists(), "psnr-vs-speedup.png written")
    with tempfile.TemporaryDirectory() as profile:
        r = subprocess.run([browser, "--headless", "--no-sandbox", "--disable-gpu",
                            f"--user-data-dir={profile}", "--dump-dom",
                            (out / "report.html").as_uri()],
                           capture_output=True, text=True, timeout=120)
    dom = r.stdout
    check(r.returncode == 0 and "</html>" in dom, f"Chromium loads report.html ({r.returncode})")
    rows = re.findall(r'<tr class="scene" data-scene="([^"]*)" data-status="(\w+)">(.*?)</tr>',
                      dom, re.S)
    check([(n, s) for n, s, _ in rows] == [("povcompare-sphere", "ok"), ("mirror", "ok"),
                                           ("povcompare-sphere-2", "error")],
          f"a row per scene, the third an error ({[(n, s) for n, s, _ in rows]})")
    if len(rows) == 3:
        check(re.search(r"broken\.json:\d+:\d+: error: unknown parameter 'radus'", rows[2][2])
              is not None, "the error row shows Glint's file:line:col message")
        for n, _s, body in rows[:2]:
            m = re.search(r'data-psnr="([^"]*)"', body)
            check(m is not None and (m.group(1) == "inf" or float(m.group(1)) >= 40),
                  f"{n}: PSNR >= 40 dB in the table ({m and m.group(1)})")
    rows_json = summary(out)["scenes"]
    mirror = rows_json[1]["rays"]["povray"]
    check(mirror["camera"] == 320 * 240 and mirror["reflection"] > 0,
          f"mirror: POV-Ray's camera rays are its rays less the reflected ones ({mirror})")
    chart = re.search(r'<img id="chart"[^>]*>', dom)
    check(chart is not None and 'data-loaded="yes"' in chart.group(0), "the chart loads")
    thumbs = re.findall(r'<img class="thumb"[^>]*>', dom)
    check(len(thumbs) == 6 and all('data-loaded="yes"' in t for t in thumbs),
          f"six thumbnails, every one loaded ({len(thumbs)})")


def case_error_row(glint, work):
    need_venv(glint)
    out = work / "error_row"
    out.mkdir(parents=True, exist_ok=True)
    g = out / "glint-own.exr"
    subprocess.run([str(glint), "render", str(DATA / "sphere.json"), "--resolution", "320x240",
                    "--spp", "1", "-o", str(g), "--quiet"], check=True)
    p = tool(glint, DATA / "sphere.pov", DATA / "sphere.pov", "--glint-scene",
             DATA / "broken.json", "--glint-scene", DATA / "sphere.json", "--ref", g, "--ref", g,
             "--out", out / "cmp")
    check(p.returncode == 1, f"exit status 1 with an error row (got {p.returncode})")
    check("Traceback" not in p.stderr, "no Python traceback")
    bad, good = summary(out / "cmp")["scenes"]
    check(bad["parsed"]["glint"] is False and bad["metrics"] is None and
          re.search(r"broken\.json:7:\d+: error: unknown parameter 'radus'", bad["error"] or "")
          is not None, f"the error row holds Glint's message ({bad['error']})")
    check(good["error"] is None and good["metrics"]["identical"],
          "the scene after it is still compared")
    check("error: " in p.stdout and "radus" in p.stdout, "the printed table shows the error")
    # No process starts, loads its plugins and renders in a millisecond.
    p = tool(glint, DATA / "sphere.pov", "--glint-scene", DATA / "sphere.json", "--ref", g,
             "--timeout", 0.001, "--out", out / "timeout")
    row = summary(out / "timeout")["scenes"][0]
    check(p.returncode == 1 and "timed out after 0.001 s" in (row["error"] or ""),
          f"--timeout: an error row ({row['error']})")
    # A Glint that cannot be started (here: executable, but no program) is one line, not a
    # traceback (one that stops starting mid-run, being relinked, is an error row instead).
    fake = out / "not-a-program"
    fake.write_text("not a program\n")
    fake.chmod(0o755)
    p = tool(fake, DATA / "sphere.pov", "--glint-scene", DATA / "sphere.json", "--ref", g,
             "--out", out / "unstartable")
    check(p.returncode == 1 and "Traceback" not in p.stderr and
          "povcompare: cannot run Glint" in p.stderr, "an unstartable Glint: one clear error")
    p = tool(glint, DATA / "sphere.pov", DATA / "mirror.pov", "--glint-scene",
             DATA / "sphere.json", "--ref", g, "--ref", g, "--out", out / "usage")
    check(p.returncode == 2 and "--glint-scene is given 1 time(s) for 2 scene(s)" in p.stderr,
          "a --glint-scene per scene or none: exit 2 otherwise")


def case_clean(glint, work):
    p = tool(glint, DATA, "--clean", "--list")
    check(p.returncode == 0, f"exit status 0 (got {p.returncode})")
    listed = [pathlib.Path(line).name for line in p.stdout.splitlines()]
    check(listed == ["mirror.pov", "sphere.pov"],
          f"only the scenes read without a warning, sorted ({listed})")
    check("--clean: 2 of 4 scenes read without a warning" in p.stderr,
          "the count of scenes kept is reported")
    p = tool(glint, DATA / "fog.pov", "--clean", "--list")
    check(p.returncode == 2 and "reads none of the scenes without a warning" in p.stderr,
          f"nothing left: a usage error, exit 2 (got {p.returncode})")


def case_metrics(glint, work):
    need_venv(glint)
    r = subprocess.run([str(ROOT / "build" / "povcompare-venv" / "bin" / "python"), __file__,
                        "metrics-in-venv", str(glint), str(work)])
    check(r.returncode == 0, "the metrics checks pass in build/povcompare-venv")


def case_metrics_in_venv(_glint, work):
    work = work / "metrics"
    import numpy as np
    sys.path.insert(0, str(ROOT / "tools" / "povcompare_lib"))
    import images
    import renderers
    shape = (24, 32, 3)
    m, _ = images.compare(np.full(shape, 0.5), np.full(shape, 0.51))
    # 0.51 - 0.5 in double is 0.01 within 2^-53 x 0.51; the mean of the squares is rounded in
    # numpy's pairwise sum by at most (log2 n + 2) x 2^-53 relative.
    bound = 20 / math.log(10) * 2.0 ** -53 * 0.51 / 0.01 + \
        10 / math.log(10) * (math.ceil(math.log2(math.prod(shape))) + 2) * 2.0 ** -53
    check(abs(m["psnr_db"] - 40) <= bound, f"offset 0.01: 40 dB ({m['psnr_db']}, within {bound})")
    m, _ = images.compare(np.full(shape, 3.0), np.full(shape, 5.0))
    check(m["identical"] and m["rmse"] == 0 and m["rmse_unclipped"] == 2,
          f"3 against 5: both clip to 1, unclipped RMSE 2 ({m['rmse']}, {m['rmse_unclipped']})")
    bad = np.full(shape, 0.25)
    bad[0, 0, 0], bad[1, 1, 1] = np.nan, np.inf
    m, err = images.compare(np.full(shape, 0.25), bad)
    check(m["non_finite_test"] == 2 and math.isfinite(m["rmse"]) and np.isfinite(err).all(),
          f"two non-finite values counted, zeroed ({m['non_finite_test']}, {m['rmse']})")
    check(abs(m["rmse"] - math.sqrt(2 * 0.25 ** 2 / bad.size)) <= 2.0 ** -52,
          f"the zeroed values differ by 0.25 ({m['rmse']})")
    work.mkdir(parents=True, exist_ok=True)
    png = work / "grey188.png"
    import matplotlib.pyplot as plt
    plt.imsave(str(png), np.full(shape, 188, dtype=np.uint8))
    img, how = images.read_image(png)
    want = ((188 / 255 + 0.055) / 1.055) ** 2.4
    # oiiotool's float of 188/255 is within 2^-24; the decode's slope is below 2.4 / 1.055.
    check(how == "sRGB-decoded" and np.all(np.abs(img - want) <= 2.4 / 1.055 * 2.0 ** -24),
          f"an 8-bit PNG is sRGB-decoded ({how}, {img[0, 0]}, want {want})")
    st = renderers.parse_povray_statistics("""Pixels:            76800   Samples:  0   Smpls/Pxl: 0.00
Rays:             286158   Saved:             30736   Max Level: 4/5
Shadow Ray Tests:            155215   Succeeded:                 45573
Reflected Rays:              140492   Total Internal:                 7
Refracted Rays:                 100
Transmitted Rays:             68766
  Trace Time:       0 hours  1 minutes  2 seconds (62.159 seconds)
              using 2 thread(s) with 120.119 CPU-seconds total
""")
    check(st is not None and st["rays"] == dict(camera=76800, shadow=155215, reflection=140492,
                                                refraction=68866) and
          st["times"]["trace"] == dict(wall_s=62.159, threads=2, cpu_s=120.119),
          f"POV-Ray's statistics parsed ({st})")
    check(renderers.parse_povray_statistics("Parse Error: x") is None,
          "no statistics: None, not zeros")


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    case, glint, work = sys.argv[1], pathlib.Path(sys.argv[2]), pathlib.Path(sys.argv[3])
    cases = {"pov": case_pov, "ref": case_ref, "report": case_report,
             "error_row": case_error_row, "clean": case_clean, "metrics": case_metrics,
             "metrics-in-venv": case_metrics_in_venv}
    if case not in cases:
        sys.exit(f"unknown case {case!r} (known: {', '.join(cases)})")
    # A fresh folder per case: a summary.json left by an earlier run must not pass for this one's.
    shutil.rmtree(work / case, ignore_errors=True)
    work.mkdir(parents=True, exist_ok=True)
    cases[case](glint, work)
    if failures:
        print(f"{len(failures)} check(s) failed", flush=True)
        sys.exit(1)


if __name__ == "__main__":
    main()
