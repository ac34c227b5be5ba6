#!/usr/bin/env python3
"""The imaginc benchmark: run time against error (issue 7).

For every scene of bench/scenes/suite.json and every sample count of a ladder,
renders with `imaginc --jit` and with the compiled render executable, and
records for each run: the wall time of the command, the compile time (the
AOT compile command, and 1x1-pixel --jit runs that measure compiling and
scene building without rendering: with --no-cache, and from imaginc's caches
of compiled code, as every --jit rung starts), the compiler's own breakdown when imaginc
prints one (an option such as --stats or --time found in `imaginc --help`),
peak memory (the child's maximum resident set, from wait4), rays per second
when printed, and the error against a converged reference of the same scene
(rendered with --ref-factor times the largest sample count, cached under
bench/.cache/ by a hash of the scene text and the options): RMSE, relMSE
(epsilon 0.01) and LDR-FLIP, measured by bench/metrics' imgcompare.

It writes a CSV, a gnuplot log-log plot of error against time per scene (when
gnuplot is installed), and, when POV-Ray is installed, runs the race: each
scene with a bench/povray/ counterpart rendered by both at the same size on the
same threads, the time each needs to reach an RMSE of 0.01 against its own
converged reference, and the ratio.

--smoke runs the smallest sizes of everything (the CTest test bench_smoke):
missing optional tools (gnuplot, povray) are skipped, a failing product command
fails the run. Python 3 standard library only.
"""

import argparse
import csv
import hashlib
import json
import math
import os
import platform
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time

BENCH_DIR = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(BENCH_DIR)
SCENES_DIR = os.path.join(BENCH_DIR, "scenes")
POVRAY_DIR = os.path.join(BENCH_DIR, "povray")
CACHE_DIR = os.path.join(BENCH_DIR, ".cache")
RACE_TARGET_RMSE = 0.01

# Adaptive sampling in the race, one setting for every scene (chosen once, not
# per scene): imaginc starts every pixel with 2 samples and takes up to 64
# where its error estimate is above E, over a ladder of E (--adaptive-ladder);
# POV-Ray runs its own recursive adaptive antialiasing (+AM2) at its default
# threshold 0.3 over a ladder of recursion depths (--povray-adaptive-ladder).
ADAPTIVE_SPP_MIN = 2
ADAPTIVE_SPP_MAX = 64
POVRAY_ADAPTIVE_THRESHOLD = 0.3

# Antialiasing by recursive subdivision (imaginc --aa-depth D --aa-threshold
# T, runtime/render/SubdivisionSampler.h), also one setting for every scene: a
# ladder of (D, T) rungs ordered by the work they are expected to take (a
# deeper split, or a lower threshold that splits more squares). It is the
# scheme of POV-Ray's +AM2, so the two adaptive ladders compare like with like.
SUBDIVISION_LADDER = [(1, 0.1), (2, 0.3), (2, 0.2), (2, 0.1), (3, 0.1)]
SUBDIVISION_SMOKE_LADDER = [(1, 0.3)]
SUBDIVISION_MAX_DEPTH = 6   # kSubdivisionMaxDepth: imaginc refuses deeper

FONT_DIRS = ["/usr/share/fonts/truetype/dejavu", "/usr/share/fonts/dejavu",
             "/usr/share/fonts/TTF"]


# ---------------------------------------------------------------- running


class Run:
    """One finished command: exit status, wall time, peak memory, output."""

    def __init__(self, cmd, rc, wall, maxrss_kb, stdout, stderr, timed_out):
        self.cmd, self.rc, self.wall = cmd, rc, wall
        self.maxrss_kb, self.stdout, self.stderr = maxrss_kb, stdout, stderr
        self.timed_out = timed_out

    @property
    def ok(self):
        return self.rc == 0 and not self.timed_out

    def describe(self):
        what = "timed out" if self.timed_out else "exit status %d" % self.rc
        tail = (self.stderr or self.stdout or "").strip().splitlines()[-8:]
        return "%s: %s\n    %s" % (" ".join(self.cmd), what, "\n    ".join(tail))


def run_measured(cmd, cwd=None, timeout=None, env=None):
    """Runs cmd; returns a Run. Output goes to temporary files (no pipe can
    fill up), the child's rusage comes from wait4 (its own peak RSS, not
    the benchmark's), and a timeout kills the child's whole process group."""
    with tempfile.TemporaryFile() as out, tempfile.TemporaryFile() as err:
        start = time.perf_counter()
        try:
            proc = subprocess.Popen(cmd, cwd=cwd, stdout=out, stderr=err, env=env,
                                    start_new_session=True)
        except OSError as e:
            return Run(cmd, 127, 0.0, 0, "", str(e), False)
        timed_out = []

        def kill():
            timed_out.append(True)
            try:
                os.killpg(proc.pid, signal.SIGKILL)
            except OSError:
                pass

        timer = threading.Timer(timeout, kill) if timeout else None
        if timer:
            timer.start()
        try:
            _, status, usage = os.wait4(proc.pid, 0)
        finally:
            if timer:
                timer.cancel()
        wall = time.perf_counter() - start
        proc.returncode = os.waitstatus_to_exitcode(status)
        out.seek(0)
        err.seek(0)
        return Run(cmd, proc.returncode, wall, usage.ru_maxrss,
                   out.read().decode("utf-8", "replace"),
                   err.read().decode("utf-8", "replace"), bool(timed_out))


STAT_LINE = re.compile(
    r"^\s*(?:imaginc:\s*)?(?:stats?[:\s]\s*)?([A-Za-z][\w .()/-]*?)\s*[:=]\s*"
    r"([-+]?\d+(?:\.\d*)?(?:[eE][-+]?\d+)?)\s*(ms|s|us|µs|Mrays/s|rays/s|MB|MiB|KB|kB)?\s*$")


def parse_stats(text):
    """Reads 'name: value [unit]' lines (what an imaginc --stats would print)
    into {normalised_name: value in seconds or plain}."""
    stats = {}
    for line in text.splitlines():
        m = STAT_LINE.match(line)
        if not m:
            continue
        name = re.sub(r"[^a-z0-9]+", "_", m.group(1).lower()).strip("_")
        value = float(m.group(2))
        unit = m.group(3) or ""
        if unit == "ms":
            value /= 1000.0
        elif unit in ("us", "µs"):
            value /= 1e6
        elif unit == "Mrays/s":
            value *= 1e6
        stats[name] = value
    return stats


# The compiler's stages as imaginc --stats names them (docs/guide.md), in the
# order a --jit run goes through them: a run from the scene cache has the
# front end and the cache load, one that compiles also the back end's.
COMPILE_STAGES = ("parse", "lower", "evaluate", "scene_cache_load", "load_back_end", "prepare", "emit",
                  "module_cache_lookup", "optimise", "codegen")


def run_figures(stats):
    """The per-run figures of a run's --stats lines (parse_stats): render,
    BVH build, rays and rays per second, the compile stages it went through
    (compile_s their sum; None when it printed none: an executable), and the
    mean samples a pixel."""
    stages = [stats[k] for k in COMPILE_STAGES if k in stats]
    return dict(render_s=stats.get("render"), bvh_s=stats.get("bvh_build"), rays=stats.get("rays"),
                rays_per_s=stats.get("rays_per_second"), parse_s=stats.get("parse"),
                evaluate_s=stats.get("evaluate"), optimise_s=stats.get("optimise"),
                codegen_s=stats.get("codegen"), compile_s=sum(stages) if stages else None,
                mean_spp=stats.get("samples_per_pixel"))


# ---------------------------------------------------------------- tools


class Tools:
    def __init__(self, build_dir):
        self.build_dir = build_dir
        bin_dir = os.path.join(build_dir, "bin")
        self.imaginc = os.path.join(bin_dir, "imaginc")
        self.imgcompare = os.path.join(bin_dir, "imgcompare")
        self.povray = shutil.which("povray")
        self.gnuplot = shutil.which("gnuplot")
        self.povray_version = None
        self.help_text = ""
        self.version = ""
        self.build_id = ""
        self.stats_flag = None
        self.has_no_specialize = False

    def probe_imaginc(self):
        r = run_measured([self.imaginc, "--help"], timeout=30)
        self.help_text = r.stdout + r.stderr
        for flag in ("--stats", "--time", "--timings", "--time-report"):
            if re.search(r"(^|\s)%s(\s|=|$)" % re.escape(flag), self.help_text, re.M):
                self.stats_flag = flag
                break
        self.has_no_specialize = "--no-specialize" in self.help_text
        v = run_measured([self.imaginc, "--version"], timeout=30)
        self.version = (v.stdout + v.stderr).strip()
        # References depend on the renderer's behaviour, which changes with
        # every build while the version string does not: they are keyed by
        # the binary's contents (a reference from an older build would make
        # every run look as if it converged to the wrong picture).
        h = hashlib.sha256()
        with open(self.imaginc, "rb") as f:
            for block in iter(lambda: f.read(1 << 20), b""):
                h.update(block)
        self.build_id = h.hexdigest()[:16]

    def gnuplot_terminal(self):
        r = run_measured([self.gnuplot, "-e", "set terminal"], timeout=30)
        text = r.stdout + r.stderr
        if re.search(r"^\s*pngcairo\s", text, re.M):
            return "pngcairo size 900,600 font ',10'"
        if re.search(r"^\s*png\s", text, re.M):
            return "png size 900,600"
        return None


def find_font_dir():
    for d in FONT_DIRS:
        if os.path.exists(os.path.join(d, "DejaVuSans.ttf")):
            return d
    return None


# ---------------------------------------------------------------- measures


def compare(tools, test, reference, failures):
    r = run_measured([tools.imgcompare, "--json", test, reference], timeout=300)
    if not r.ok:
        failures.append("imgcompare failed: " + r.describe())
        return None
    try:
        return json.loads(r.stdout)
    except ValueError:
        failures.append("imgcompare printed no JSON: " + r.stdout[:200])
        return None


def file_hash(*parts):
    h = hashlib.sha256()
    for p in parts:
        h.update(p.encode("utf-8") if isinstance(p, str) else p)
        h.update(b"\0")
    return h.hexdigest()[:24]


def adaptive_args(error):
    """imaginc's options for one rung of the adaptive ladder."""
    return ["--spp-min", str(ADAPTIVE_SPP_MIN), "--spp-max", str(ADAPTIVE_SPP_MAX), "--error", "%g" % error]


def subdivision_args(depth, threshold):
    """imaginc's options for one rung of the subdivision ladder."""
    return ["--aa-depth", str(depth), "--aa-threshold", "%g" % threshold]


def subdivision_label(depth, threshold):
    """The rung as the tables show it when imaginc prints no sample count."""
    return "D%d T%g" % (depth, threshold)


def povray_sampling_args(quality, adaptive_depth=None):
    """POV-Ray's antialiasing options. Uniform ladder (adaptive_depth None):
    quality 1 is no antialiasing; above, every pixel that differs at all from
    a neighbour gets quality x quality jittered samples (+A0.0 +AM1). The
    adaptive ladder: recursive supersampling (+AM2) to adaptive_depth levels
    where neighbouring samples differ by more than POV-Ray's default
    threshold."""
    if adaptive_depth is not None:
        return ["+A%g" % POVRAY_ADAPTIVE_THRESHOLD, "+AM2", "+R%d" % adaptive_depth, "+J"]
    if quality <= 1:
        return ["-A"]
    return ["+A0.0", "+AM1", "+R%d" % quality, "+J"]


def race_best(candidates):
    """candidates: [(mode, time, how)] of one renderer, time None where the
    mode never got there. Returns the fastest (mode, time, how), or (None,
    None, None). A measured or interpolated time beats an extrapolated one
    (a guess past the ladder's end) whatever their values."""
    known = [c for c in candidates if c[1]]
    if not known:
        return None, None, None
    inside = [c for c in known if c[2] != "extrapolated"]
    return min(inside or known, key=lambda c: c[1])


# The race's modes of each renderer, as race_entry reads them from `modes`.
RACE_MODES = dict(imaginc=("jit", "jit_adaptive", "jit_subdiv"),
                  exe=("exe", "exe_adaptive", "exe_subdiv"),
                  povray=("povray", "povray_adaptive"))


def race_entry(scene, modes):
    """One scene's race: modes maps each key of RACE_MODES' lists to the
    (mode, time, how) of time_to_reach (a missing key: that mode was not
    run). Each renderer's time is its best mode's (race_best), the ratios
    POV-Ray's over imaginc's and over the executable's."""
    entry = dict(scene=scene, modes=modes)
    for renderer, keys in RACE_MODES.items():
        entry[renderer] = race_best([modes[k] for k in keys if k in modes])
    pov = entry["povray"][1]
    entry["ratio"] = pov / entry["imaginc"][1] if pov and entry["imaginc"][1] else None
    entry["exe_ratio"] = pov / entry["exe"][1] if pov and entry["exe"][1] else None
    return entry


def race_line(entry):
    """The race of one scene on one line: each renderer's best time and its
    mode, then every mode's time."""
    def best(c):
        return "%s s (%s, %s)" % (fmt(c[1], 3), c[0], c[2]) if c[1] else "not reached"

    every = " ".join("%s=%s%s" % (k, fmt(c[1], 3), " (extrapolated)" if c[2] == "extrapolated" else "")
                     for k, c in entry["modes"].items())
    return "%s: imaginc --jit %s, executable %s, POV-Ray %s; POV-Ray/jit %s, POV-Ray/exe %s; every mode: %s" % (
        entry["scene"], best(entry["imaginc"]), best(entry["exe"]), best(entry["povray"]),
        fmt(entry["ratio"], 3), fmt(entry["exe_ratio"], 3), every)


def less_start(points, start):
    """points: [(time, error)] of whole commands; start: the wall time of
    the same renderer's command at 1x1 pixels (process start, parsing,
    compiling or loading the compiled scene, and whatever fixed waits the
    program has). Returns the points with that subtracted, dropping a rung
    not clearly longer than the start (its difference is timing noise);
    [] when start is unknown."""
    if not start or start <= 0:
        return []
    return [(t - start, e) for t, e in points if t and t - start > 0.02 * t + 0.005]


POVRAY_TIME_LINE = re.compile(r"^\s*(Parse|Bounding|Photon|Radiosity|Trace) Time:.*\(([0-9.]+) seconds\)", re.M)


def povray_own_seconds(text):
    """The seconds POV-Ray's statistics give for rendering: photons,
    radiosity and tracing. Not parsing and bounding, which correspond to
    what imaginc's 1x1 command (subtracted from its times) does: evaluate
    the script, build the scene and its BVH. None when it printed no Trace
    Time."""
    parts = {name: float(sec) for name, sec in POVRAY_TIME_LINE.findall(text)}
    if "Trace" not in parts:
        return None
    return sum(v for name, v in parts.items() if name not in ("Parse", "Bounding"))


def time_error_front(points):
    """points: [(time, error)] of one mode's rungs, in any order. Returns the
    rungs no faster rung beats on error, sorted by time: the least error the
    mode was measured to reach within each time. A rung that a faster (or
    equally fast) rung matches or beats on error says nothing about the
    time the target needs, whatever its place in the ladder."""
    pts = sorted((t, e) for t, e in points if t and t > 0 and e is not None and e >= 0)
    front = []
    for t, e in pts:
        if not front or e < front[-1][1]:
            if front and front[-1][0] == t:
                front[-1] = (t, e)
            else:
                front.append((t, e))
    return front


def time_to_reach(points, target):
    """points: [(time, error)] of one mode's rungs. Returns (time, how) for
    the first crossing of `target` along the mode's time-error front
    (time_error_front), interpolated in log-log between the fastest rung
    that reaches it and the front's rung before (a faster rung that misses);
    extrapolated along the front's last two rungs (a power law) when no rung
    gets there. how: 'measured', 'interpolated', 'extrapolated' or None.

    The adaptive and subdivision ladders are ordered by their settings, not
    by time or error: a rung may take longer than the next one and reach
    less. Read in the ladder's order, the crossing would be interpolated
    from whichever rung happens to come before it, though a faster one may
    have measured a lower error (time_to_reach_in_order, the reading
    before)."""
    return time_to_reach_in_order(time_error_front(points), target)


def time_to_reach_in_order(points, target):
    """points: [(time, error)] in the order of the ladder. Returns (time,
    how) for the first crossing of `target` in that order, interpolated in
    log-log between the rungs around it; extrapolated along the last two
    rungs when the ladder never gets there. Where the rung before the
    crossing took at least as long as the crossing rung, the crossing rung's
    own time is the answer. On a time-error front (times rising, errors
    falling) this is time_to_reach."""
    pts = [(t, e) for t, e in points if t and t > 0 and e is not None and e >= 0]
    if not pts:
        return None, None
    for i, (t, e) in enumerate(pts):
        if e <= target:
            if i == 0:
                return t, "measured"
            t0, e0 = pts[i - 1]
            if e0 <= 0 or e <= 0 or e0 == e or t0 >= t:
                return t, "measured"
            f = (math.log(target) - math.log(e0)) / (math.log(e) - math.log(e0))
            return math.exp(math.log(t0) + f * (math.log(t) - math.log(t0))), "interpolated"
    if len(pts) >= 2:
        (t0, e0), (t1, e1) = pts[-2], pts[-1]
        if e0 > e1 > 0 and t1 > t0:
            slope = (math.log(e1) - math.log(e0)) / (math.log(t1) - math.log(t0))
            if slope < 0:
                return math.exp(math.log(t1) + (math.log(target) - math.log(e1)) / slope), "extrapolated"
    return None, None


# ---------------------------------------------------------------- the suite


def load_suite(names, font_dir):
    with open(os.path.join(SCENES_DIR, "suite.json")) as f:
        suite = json.load(f)["scenes"]

    def subst(args):
        out = []
        for a in args or []:
            if "@FONTS@" in a:
                if not font_dir:
                    return None
                a = a.replace("@FONTS@", font_dir)
            out.append(a)
        return out

    scenes = []
    for s in suite:
        if names and s["name"] not in names:
            continue
        s = dict(s)
        s["path"] = os.path.join(SCENES_DIR, s["file"])
        s["compile_args"] = subst(s.get("compile_args"))
        s["render_args"] = subst(s.get("render_args"))
        s["povray_files"] = subst(s.get("povray_files"))
        s["missing_font"] = s["compile_args"] is None or s["povray_files"] is None
        scenes.append(s)
    return scenes


class Bench:
    def __init__(self, args, tools):
        self.args, self.tools = args, tools
        self.rows = []          # one dict per run, the CSV
        self.failures = []      # product commands that failed
        self.skipped = []       # parts skipped, and why
        self.notes = []
        self.race = []
        self.scaling = []
        self.compile_info = {}  # scene -> breakdown
        os.makedirs(args.out, exist_ok=True)
        self.pictures = os.path.join(args.out, "pictures")
        os.makedirs(self.pictures, exist_ok=True)

    # -- helpers

    def smaller_copy(self, scene):
        """The smoke run's version of a scene: its text with the suite's
        substitutions (smaller loops), written beside the smoke's pictures
        (imports resolve from the original folder through -I)."""
        with open(scene["path"]) as f:
            text = f.read()
        for old, new in scene["smoke_substitute"].items():
            if old not in text:
                self.notes.append("smoke: '%s' not found in %s" % (old, scene["file"]))
            text = text.replace(old, new)
        path = os.path.join(self.args.out, "scenes", scene["file"])
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "w") as f:
            f.write(text)
        scene["compile_args"] = ["-I", SCENES_DIR] + scene["compile_args"]
        return path

    def render_common(self, spp, seed, size=None):
        w, h = size or self.args.size
        a = ["--size", "%dx%d" % (w, h), "--spp", str(spp), "--seed", str(seed), "--quiet"]
        if self.args.threads:
            a += ["--threads", str(self.args.threads)]
        if self.tools.stats_flag:
            a.append(self.tools.stats_flag)
        return a

    def jit_cmd(self, scene, out, spp, seed, size=None, extra=()):
        cmd = [self.tools.imaginc, "--jit", scene["path"], "-o", out]
        cmd += scene["compile_args"] + scene["render_args"] + self.render_common(spp, seed, size)
        return cmd + list(extra)

    def product(self, run, what):
        """Records a failed product command; returns run.ok."""
        if not run.ok:
            self.failures.append("%s: %s" % (what, run.describe()))
        return run.ok

    def reference(self, scene):
        """The converged picture of a scene, rendered once per scene text and
        options and kept in bench/.cache/."""
        spp = self.args.ref_factor * max(self.args.ladder)
        w, h = self.args.size
        with open(scene["path"], "rb") as f:
            text = f.read()
        options = " ".join(scene["compile_args"] + scene["render_args"] +
                           ["%dx%d" % (w, h), "spp=%d" % spp, "seed=%d" % self.args.ref_seed,
                            "threads-independent"])
        key = file_hash(text, options, self.tools.version, self.tools.build_id)
        os.makedirs(CACHE_DIR, exist_ok=True)
        path = os.path.join(CACHE_DIR, "%s-%dx%d-%dspp-%s.png" % (scene["name"], w, h, spp, key))
        if os.path.exists(path) and not self.args.refresh_references:
            return path, None
        tmp = path + ".tmp.png"
        r = run_measured(self.jit_cmd(scene, tmp, spp, self.args.ref_seed), timeout=self.args.timeout * 8)
        if not self.product(r, "reference of %s" % scene["name"]):
            return None, r
        os.replace(tmp, path)
        return path, r

    def add_row(self, **row):
        self.rows.append(row)
        return row

    def check_figures(self):
        """With --stats, every imaginc run must have printed its render time,
        BVH build and rays per second: a run without them is a failure (the
        smoke run in the test command then catches a report that changed)."""
        if not self.tools.stats_flag:
            return
        for r in self.rows:
            if r["mode"].startswith("povray"):
                continue
            missing = [k for k in ("render_s", "bvh_s", "rays_per_s") if r.get(k) is None]
            if r.get("render_estimated"):
                missing.append("render_s (estimated)")
            if missing:
                self.failures.append("%s %s: no %s in the run's %s lines" % (
                    r["scene"], r["mode"], ", ".join(missing), self.tools.stats_flag))

    @staticmethod
    def compile_of(mode, info, fig):
        """A row's compile time: the stages the run printed (a --jit run from
        the scene cache: the front end and the cache load), or for an
        executable those of the AOT compile that made it (its link included),
        or failing both the whole compile command."""
        if fig["compile_s"] is not None:
            return fig["compile_s"]
        if mode.startswith("exe"):
            stages = [info["aot_stat_" + k] for k in COMPILE_STAGES + ("link",) if "aot_stat_" + k in info]
            return sum(stages) if stages else info.get("aot_compile_s")
        return info.get("jit_compile_s")

    @staticmethod
    def rate_of(fig, render_s):
        if fig["rays_per_s"] is not None:
            return fig["rays_per_s"]
        return fig["rays"] / render_s if fig["rays"] and render_s else None

    def figure_columns(self, mode, info, fig, render_s):
        """A row's columns from the run's --stats figures (run_figures)."""
        return dict(compile_s=self.compile_of(mode, info, fig), parse_s=fig["parse_s"],
                    evaluate_s=fig["evaluate_s"], optimise_s=fig["optimise_s"], codegen_s=fig["codegen_s"],
                    bvh_s=fig["bvh_s"], rays=fig["rays"], rays_per_s=self.rate_of(fig, render_s))

    # -- compile-time breakdown

    def timed(self, cmd, **kw):
        """A measured run of a ladder's rung, repeated --repeat times: the
        fastest successful one (another tenant of a shared machine only ever
        slows a run down), or the first failure."""
        best = None
        for _ in range(max(1, self.args.repeat)):
            r = run_measured(cmd, **kw)
            if not r.ok:
                return r
            if best is None or r.wall < best.wall:
                best = r
        return best

    def cached_start(self, scene, tiny, extra, what):
        """Wall time of a 1x1 --jit run once the caches hold the scene (a
        first run fills them), or None when a run failed."""
        for attempt in range(2):
            r = run_measured(self.jit_cmd(scene, tiny, 1, 1, size=(1, 1), extra=extra), timeout=self.args.timeout)
            if not self.product(r, "%s %s" % (what, scene["name"])):
                return None
        return r.wall

    def measure_compile(self, scene):
        """Coarse stages from the driver's own modes (each a whole command):
        --syntax-only (read, parse, check), --eval (and evaluate the script,
        build the scene), a 1x1-pixel --jit run (and compile to native code,
        build the BVH, render one pixel) with --no-cache and one from the
        caches, and the AOT compile command."""
        info = {}
        base = [self.tools.imaginc] + scene["compile_args"]
        clock = scene["render_args"][scene["render_args"].index("--clock"):][:2] \
            if "--clock" in scene["render_args"] else []
        r = run_measured(base + ["--syntax-only", scene["path"]], timeout=self.args.timeout)
        if self.product(r, "imaginc --syntax-only %s" % scene["name"]):
            info["syntax_s"] = r.wall
        r = run_measured(base + ["--eval", scene["path"]] + clock, timeout=self.args.timeout)
        if self.product(r, "imaginc --eval %s" % scene["name"]):
            info["eval_s"] = r.wall
            info["eval_rss_mb"] = r.maxrss_kb / 1024.0
        tiny = os.path.join(self.pictures, "%s-1x1.png" % scene["name"])
        r = run_measured(self.jit_cmd(scene, tiny, 1, 1, size=(1, 1), extra=["--no-cache"]),
                         timeout=self.args.timeout)
        if self.product(r, "imaginc --jit --no-cache (1x1) %s" % scene["name"]):
            info["jit_compile_s"] = r.wall
            info.update({"stat_" + k: v for k, v in parse_stats(r.stdout + r.stderr).items()})
        # The rungs below start from imaginc's caches of compiled code, as a
        # user's second render does: fill them, then time such a start.
        info["jit_startup_s"] = self.cached_start(scene, tiny, [], "imaginc --jit (1x1)")
        if self.tools.has_no_specialize and not self.args.no_generic:
            tiny = os.path.join(self.pictures, "%s-generic-1x1.png" % scene["name"])
            info["generic_startup_s"] = self.cached_start(scene, tiny, ["--no-specialize"],
                                                          "imaginc --jit --no-specialize (1x1)")
        if not self.args.no_exe:
            exe = os.path.join(self.args.out, "exe", scene["name"])
            os.makedirs(os.path.dirname(exe), exist_ok=True)
            stats_flag = [self.tools.stats_flag] if self.tools.stats_flag else []
            r = run_measured(base + [scene["path"], "-o", exe] + stats_flag, timeout=self.args.timeout * 2)
            if self.product(r, "imaginc (compile) %s" % scene["name"]):
                info["aot_compile_s"] = r.wall
                info.update({"aot_stat_" + k: v for k, v in parse_stats(r.stdout + r.stderr).items()})
                info["aot_rss_mb"] = r.maxrss_kb / 1024.0
                info["exe"] = exe
                try:
                    info["exe_bytes"] = os.path.getsize(exe)
                except OSError:
                    pass
                tiny = os.path.join(self.pictures, "%s-exe-1x1.png" % scene["name"])
                r = run_measured([exe, "-o", tiny] + scene["render_args"] +
                                 self.render_common(1, 1, size=(1, 1)), timeout=self.args.timeout)
                if self.product(r, "executable (1x1) %s" % scene["name"]):
                    info["exe_startup_s"] = r.wall
        self.compile_info[scene["name"]] = info
        return info

    # -- one scene

    def run_scene(self, scene):
        name = scene["name"]
        if scene["missing_font"]:
            self.skipped.append("%s: no DejaVuSans.ttf found for its text" % name)
            return
        print("== %s" % name, flush=True)
        info = self.measure_compile(scene)
        ref, _ = self.reference(scene)
        if not ref:
            return
        w, h = self.args.size
        modes = [("jit", None)]
        if info.get("exe"):
            modes.append(("exe", info["exe"]))
        if self.tools.has_no_specialize and not self.args.no_generic:
            modes.append(("jit-generic", None))
        for spp in self.args.ladder:
            for mode, exe in modes:
                if mode == "jit-generic" and spp != self.args.generic_spp:
                    continue
                out = os.path.join(self.pictures, "%s-%s-%dspp.png" % (name, mode, spp))
                if mode == "exe":
                    cmd = [exe, "-o", out] + scene["render_args"] + self.render_common(spp, self.args.seed)
                    startup = info.get("exe_startup_s")
                else:
                    extra = ["--no-specialize"] if mode == "jit-generic" else []
                    cmd = self.jit_cmd(scene, out, spp, self.args.seed, extra=extra)
                    startup = info.get("jit_startup_s" if mode == "jit" else "generic_startup_s")
                r = self.timed(cmd, timeout=self.args.timeout)
                if not self.product(r, "%s %s %d spp" % (mode, name, spp)):
                    continue
                fig = run_figures(parse_stats(r.stdout + r.stderr))
                m = compare(self.tools, out, ref, self.failures) or {}
                render_s = fig["render_s"]
                estimated = False
                if render_s is None and startup is not None and r.wall - startup > 0.02 * r.wall + 0.005:
                    # Only a difference well above the timing noise means anything.
                    render_s, estimated = r.wall - startup, True
                same = None
                if mode != "jit":
                    jit_out = os.path.join(self.pictures, "%s-jit-%dspp.png" % (name, spp))
                    if os.path.exists(jit_out):
                        d = compare(self.tools, out, jit_out, self.failures) or {}
                        same = d.get("worst") == 0
                        if mode == "exe" and same is False:
                            self.notes.append("%s at %d spp: the executable's picture differs from --jit's "
                                              "(worst %s/255): issue 3 wants them identical" % (name, spp, d.get("worst")))
                row = self.add_row(scene=name, mode=mode, spp=spp, width=w, height=h,
                                   threads=self.args.threads or os.cpu_count(),
                                   wall_s=r.wall, render_s=render_s, render_estimated=estimated,
                                   peak_rss_mb=r.maxrss_kb / 1024.0,
                                   **self.figure_columns(mode, info, fig, render_s),
                                   rmse=m.get("rmse"), relmse=m.get("relmse"), flip=m.get("flip"),
                                   flip_max=m.get("flip_max"), worst=m.get("worst"), over_k=m.get("over_k"),
                                   same_as_jit=same)
                print("  %-11s %5d spp  %s" % (mode, spp, describe_row(row)), flush=True)
        self.run_adaptive(scene, info, ref)
        self.run_subdivision(scene, info, ref)

    def sampled_run(self, scene, info, ref, mode, exe, out, sampling, what):
        """One render of the adaptive or subdivision ladder: --jit (exe None)
        or the executable, with the common render args and `sampling`.
        Returns (run, metrics, startup, render_s), or None when it failed."""
        if exe:
            cmd = [exe, "-o", out] + scene["render_args"] + self.render_common(1, self.args.seed) + sampling
        else:
            cmd = self.jit_cmd(scene, out, 1, self.args.seed, extra=sampling)
        r = self.timed(cmd, timeout=self.args.timeout)
        if not self.product(r, what):
            return None
        m = compare(self.tools, out, ref, self.failures) or {}
        startup = info.get("exe_startup_s" if exe else "jit_startup_s")
        fig = run_figures(parse_stats(r.stdout + r.stderr))
        render_s, estimated = fig["render_s"], False
        if render_s is None and startup is not None and r.wall - startup > 0.02 * r.wall + 0.005:
            render_s, estimated = r.wall - startup, True   # only a difference well above the timing noise
        return r, m, fig, render_s, estimated

    def add_sampled_row(self, name, mode, done, **rung):
        """The CSV row of one sampled_run (`done`), with the rung's own columns."""
        r, m, fig, render_s, estimated = done
        w, h = self.args.size
        info = self.compile_info.get(name, {})
        return self.add_row(scene=name, mode=mode, width=w, height=h, threads=self.args.threads or os.cpu_count(),
                            wall_s=r.wall, render_s=render_s, render_estimated=estimated,
                            peak_rss_mb=r.maxrss_kb / 1024.0, **self.figure_columns(mode, info, fig, render_s),
                            rmse=m.get("rmse"), relmse=m.get("relmse"), flip=m.get("flip"),
                            flip_max=m.get("flip_max"), worst=m.get("worst"), over_k=m.get("over_k"), **rung)

    def run_subdivision(self, scene, info, ref):
        """--jit, and the executable when there is one, over the subdivision
        ladder (subdivision_args): modes jit-subdiv and exe-subdiv, with the
        rung in aa_depth and aa_threshold, and spp the mean samples a pixel
        when imaginc prints it (it is about 1 plus what the splits took, not
        known in advance)."""
        name = scene["name"]
        runs = [("jit-subdiv", None)]
        if info.get("exe"):
            runs.append(("exe-subdiv", info["exe"]))
        for depth, threshold in self.args.subdivision_ladder:
            jit_out = None   # --jit's picture of this rung, once rendered by this run (not an old file)
            for mode, exe in runs:
                out = os.path.join(self.pictures, "%s-%s-d%d-t%g.png" % (name, mode, depth, threshold))
                done = self.sampled_run(scene, info, ref, mode, exe, out, subdivision_args(depth, threshold),
                                        "%s %s %s" % (mode, name, subdivision_label(depth, threshold)))
                if not done:
                    continue
                r, m = done[0], done[1]
                mean_spp = done[2]["mean_spp"]
                same = None
                if not exe:
                    jit_out = out
                elif jit_out:
                    # Subdivision samples are drawn from their grid point alone, so the executable
                    # must give --jit's pixels at the same rung (issue 3), as in uniform sampling.
                    d = compare(self.tools, out, jit_out, self.failures) or {}
                    same = d.get("worst") == 0
                    if same is False:
                        self.notes.append("%s at %s: the executable's picture differs from --jit's (worst "
                                          "%s/255): issue 3 wants them identical" % (
                                              name, subdivision_label(depth, threshold), d.get("worst")))
                row = self.add_sampled_row(name, mode, done, spp=mean_spp, aa_depth=depth,
                                           aa_threshold=threshold, same_as_jit=same)
                print("  %-12s %-9s %s" % (mode, subdivision_label(depth, threshold), describe_row(row)),
                      flush=True)

    def run_adaptive(self, scene, info, ref):
        """--jit, and the executable when there is one, over the adaptive
        ladder (adaptive_args): modes jit-adaptive and exe-adaptive, spp the
        most a pixel may take, error_target E."""
        name = scene["name"]
        runs = [("jit-adaptive", None)]
        if info.get("exe"):
            runs.append(("exe-adaptive", info["exe"]))
        for e in self.args.adaptive_ladder:
            for mode, exe in runs:
                out = os.path.join(self.pictures, "%s-%s-e%g.png" % (name, mode, e))
                done = self.sampled_run(scene, info, ref, mode, exe, out, adaptive_args(e),
                                        "%s %s E %g" % (mode, name, e))
                if not done:
                    continue
                row = self.add_sampled_row(name, mode, done, spp=ADAPTIVE_SPP_MAX, error_target=e,
                                           mean_spp=done[2]["mean_spp"])
                print("  %-12s E %-7g %s" % (mode, e, describe_row(row)), flush=True)

    # -- the race against POV-Ray

    def povray_cmd(self, scene, pov, out, quality, size, adaptive_depth=None):
        """quality: Declare=Quality (area light grids and focal blur scale with
        it, bench/povray/README.md) and the uniform grid; adaptive_depth: the
        adaptive ladder's rung instead (povray_sampling_args)."""
        w, h = size
        cmd = [self.tools.povray, "+I" + pov, "+O" + out, "+FN8", "+W%d" % w, "+H%d" % h,
               "-D", "-P", "-V", "+Q9", "File_Gamma=1.0", "Declare=Quality=%d" % quality]
        cmd += povray_sampling_args(quality, adaptive_depth)
        if self.args.threads:
            cmd.append("+WT%d" % self.args.threads)
        return cmd

    def run_race(self, scenes):
        if not self.tools.povray:
            self.skipped.append("the POV-Ray race: povray is not installed (apt-get install povray)")
            return
        size = self.args.race_size
        work = os.path.join(self.args.out, "povray")
        os.makedirs(work, exist_ok=True)
        for scene in scenes:
            if not scene.get("povray") or scene["missing_font"]:
                continue
            if self.args.smoke and not scene.get("smoke_race"):
                continue
            src = os.path.join(POVRAY_DIR, scene["povray"])
            if not os.path.exists(src):
                self.skipped.append("race %s: %s is missing" % (scene["name"], src))
                continue
            # POV-Ray's file I/O restrictions allow the current directory: work there.
            pov = os.path.join(work, os.path.basename(src))
            shutil.copyfile(src, pov)
            for extra in scene["povray_files"] or []:
                shutil.copyfile(extra, os.path.join(work, os.path.basename(extra)))
            print("== race %s" % scene["name"], flush=True)
            ladder = self.args.povray_ladder
            ref_q = self.args.povray_ref_quality
            ref = self.povray_reference(scene, pov, work, ref_q, size)
            if not ref:
                continue
            pov_start = self.povray_start(scene, pov, work)
            pov_points, pov_own = [], []
            for q in ladder:
                out = os.path.join(work, "%s-q%d.png" % (scene["name"], q))
                r = self.timed(self.povray_cmd(scene, os.path.basename(pov), os.path.basename(out),
                                               q, size), cwd=work, timeout=self.args.timeout)
                if not r.ok:
                    self.skipped.append("race %s q%d: povray failed: %s" % (scene["name"], q, r.describe()))
                    continue
                m = compare(self.tools, out, ref, self.failures) or {}
                pov_points.append((r.wall, m.get("rmse")))
                pov_own.append((povray_own_seconds(r.stdout + r.stderr), m.get("rmse")))
                self.add_row(scene=scene["name"], mode="povray", spp=q * q if q > 1 else 1,
                             width=size[0], height=size[1], threads=self.args.threads or os.cpu_count(),
                             wall_s=r.wall, peak_rss_mb=r.maxrss_kb / 1024.0, rmse=m.get("rmse"),
                             relmse=m.get("relmse"), flip=m.get("flip"), flip_max=m.get("flip_max"),
                             worst=m.get("worst"), over_k=m.get("over_k"), povray_quality=q)
                print("  povray q%-3d %8.3f s  rmse %s" % (q, r.wall, fmt(m.get("rmse"))), flush=True)
            pov_adaptive, pov_adaptive_own = [], []
            for depth in self.args.povray_adaptive_ladder:
                out = os.path.join(work, "%s-adaptive-r%d.png" % (scene["name"], depth))
                r = self.timed(self.povray_cmd(scene, os.path.basename(pov), os.path.basename(out),
                                               depth, size, adaptive_depth=depth),
                               cwd=work, timeout=self.args.timeout)
                if not r.ok:
                    self.skipped.append("race %s adaptive R%d: povray failed: %s" % (scene["name"], depth, r.describe()))
                    continue
                m = compare(self.tools, out, ref, self.failures) or {}
                pov_adaptive.append((r.wall, m.get("rmse")))
                pov_adaptive_own.append((povray_own_seconds(r.stdout + r.stderr), m.get("rmse")))
                self.add_row(scene=scene["name"], mode="povray-adaptive", spp=(2 ** depth + 1) ** 2,
                             width=size[0], height=size[1], threads=self.args.threads or os.cpu_count(),
                             wall_s=r.wall, peak_rss_mb=r.maxrss_kb / 1024.0, rmse=m.get("rmse"),
                             relmse=m.get("relmse"), flip=m.get("flip"), flip_max=m.get("flip_max"),
                             worst=m.get("worst"), over_k=m.get("over_k"), povray_quality=depth,
                             error_target=POVRAY_ADAPTIVE_THRESHOLD)
                print("  povray adaptive R%-2d %8.3f s  rmse %s" % (depth, r.wall, fmt(m.get("rmse"))), flush=True)

            def ours(mode):
                return [(row["wall_s"], row["rmse"]) for row in self.rows
                        if row["scene"] == scene["name"] and row["mode"] == mode
                        and (row["width"], row["height"]) == tuple(size)]

            def reach(mode, points, crossing=time_to_reach):
                t, how = crossing(points, RACE_TARGET_RMSE)
                return mode, t, how

            # Each mode's ladder: (mode, its points as whole commands, the
            # same without the command's start). The same race without
            # starts: imaginc's times less its command at 1x1 (process start,
            # cached compiled scene, script, scene and BVH build), POV-Ray's
            # trace time from its own statistics (its front end's waits
            # overlap its work, so subtracting its 1x1 command would take too
            # much off). Each ladder is read along its time-error front
            # (time_to_reach); entry["in_order"] keeps the reading in ladder
            # order (rows are added in ladder order), printed beside it.
            info = self.compile_info.get(scene["name"], {})
            starts = dict(jit=info.get("jit_startup_s"), exe=info.get("exe_startup_s"), povray=pov_start)
            ladders = {}
            for renderer in ("jit", "exe"):
                for suffix, mode, rows in (("", "uniform", ""), ("_adaptive", "adaptive", "-adaptive"),
                                           ("_subdiv", "subdivision", "-subdiv")):
                    points = ours(renderer + rows)
                    ladders[renderer + suffix] = (mode, points, less_start(points, starts[renderer]))
            ladders["povray"] = ("uniform", pov_points, pov_own)
            ladders["povray_adaptive"] = ("adaptive", pov_adaptive, pov_adaptive_own)
            entry = race_entry(scene["name"], {k: reach(mode, whole) for k, (mode, whole, _) in ladders.items()})
            entry["net"] = race_entry(scene["name"], {k: reach(mode, net) for k, (mode, _, net) in ladders.items()})
            entry["in_order"] = race_entry(scene["name"], {k: reach(mode, whole, time_to_reach_in_order)
                                                           for k, (mode, whole, _) in ladders.items()})
            entry["starts"] = starts
            self.race.append(entry)
            print("  race %s" % race_line(entry), flush=True)
            print("  race without starts (imaginc less its 1x1 command: jit %s s, exe %s s; POV-Ray's own "
                  "statistics; its 1x1 command %s s): %s" % (
                      fmt(starts["jit"], 3), fmt(starts["exe"], 3), fmt(pov_start, 3), race_line(entry["net"])),
                  flush=True)

    def povray_start(self, scene, pov, work):
        """Wall time of POV-Ray's command at 1x1 pixels without antialiasing,
        the fastest of --repeat runs (at least 2): its start, parse and fixed
        waits. None when it failed."""
        out = os.path.join(work, "%s-1x1.png" % scene["name"])
        best = None
        for _ in range(max(2, self.args.repeat)):
            r = run_measured(self.povray_cmd(scene, os.path.basename(pov), os.path.basename(out), 1, (1, 1)),
                             cwd=work, timeout=self.args.timeout)
            if not r.ok:
                self.skipped.append("race %s 1x1: povray failed: %s" % (scene["name"], r.describe()))
                return None
            best = r.wall if best is None else min(best, r.wall)
        return best

    def povray_reference(self, scene, pov, work, quality, size):
        """POV-Ray's converged picture of a scene, kept in bench/.cache/ under
        a hash of the .pov text, the files beside it, the command and POV-Ray's
        version (it changes only when one of them does)."""
        cmd = self.povray_cmd(scene, os.path.basename(pov), "REF.png", quality, size)
        parts = []
        for f in [pov] + (scene["povray_files"] or []):
            with open(f, "rb") as fh:
                parts.append(fh.read())
        if not self.tools.povray_version:
            v = run_measured([self.tools.povray, "--version"], timeout=30)
            self.tools.povray_version = (v.stdout + v.stderr).strip().splitlines()[:1] or ["?"]
        key = file_hash(" ".join(cmd[1:]), " ".join(self.tools.povray_version), *parts)
        os.makedirs(CACHE_DIR, exist_ok=True)
        cached = os.path.join(CACHE_DIR, "povray-%s-%dx%d-q%d-%s.png" % (scene["name"], size[0], size[1], quality, key))
        if os.path.exists(cached) and not self.args.refresh_references:
            return cached
        out = "%s-ref-q%d.png" % (scene["name"], quality)
        r = run_measured(self.povray_cmd(scene, os.path.basename(pov), out, quality, size),
                         cwd=work, timeout=self.args.timeout * 8)
        if not r.ok:
            # POV-Ray is the peer, not the product: its failure skips the race.
            self.skipped.append("race %s: povray failed: %s" % (scene["name"], r.describe()))
            return None
        shutil.move(os.path.join(work, out), cached + ".tmp.png")   # work may be on another file system
        os.replace(cached + ".tmp.png", cached)
        return cached

    # -- time per ray against object count

    def run_scaling(self):
        counts = self.args.scaling
        if not counts:
            return
        work = os.path.join(self.args.out, "scaling")
        os.makedirs(work, exist_ok=True)
        print("== scaling", flush=True)
        for n in counts:
            side = max(1, int(round(math.sqrt(n))))
            path = os.path.join(work, "spheres_%d.img" % (side * side))
            with open(path, "w") as f:
                f.write(scaling_scene(side))
            scene = dict(name="spheres_%d" % (side * side), path=path, compile_args=[], render_args=[])
            out = os.path.join(work, "spheres_%d.png" % (side * side))
            r = run_measured(self.jit_cmd(scene, out, 1, 1), timeout=self.args.timeout * 4)
            if not self.product(r, "scaling %d spheres" % (side * side)):
                continue
            tiny = run_measured(self.jit_cmd(scene, out + ".1x1.png", 1, 1, size=(1, 1)),
                                timeout=self.args.timeout * 4)
            if not self.product(tiny, "scaling %d spheres (1x1)" % (side * side)):
                continue
            fig = run_figures(parse_stats(r.stdout + r.stderr))
            w, h = self.args.size
            render = fig["render_s"]
            if render is None and r.wall - tiny.wall > 0.02 * r.wall + 0.005:
                render = r.wall - tiny.wall
            self.scaling.append(dict(objects=side * side, wall_s=r.wall, startup_s=tiny.wall,
                                     render_s=render, bvh_s=fig["bvh_s"],
                                     ns_per_primary=render / (w * h) * 1e9 if render else None,
                                     peak_rss_mb=r.maxrss_kb / 1024.0,
                                     bytes_per_object=None))
            print("  %8d objects  at 1x1 %.3f s  whole %.3f s  render %s s  peak %.0f MB" % (
                side * side, tiny.wall, r.wall, fmt(render), r.maxrss_kb / 1024.0), flush=True)

    # -- outputs

    def write_csv(self):
        path = os.path.join(self.args.out, "bench.csv")
        fields = ["scene", "mode", "spp", "mean_spp", "error_target", "aa_depth", "aa_threshold", "povray_quality", "width", "height", "threads", "wall_s",
                  "compile_s", "render_s", "render_estimated", "parse_s", "evaluate_s", "optimise_s",
                  "codegen_s", "bvh_s", "rays", "rays_per_s", "peak_rss_mb", "rmse", "relmse",
                  "flip", "flip_max", "worst", "over_k", "same_as_jit"]
        with open(path, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=fields, extrasaction="ignore")
            w.writeheader()
            for row in self.rows:
                w.writerow({k: ("" if row.get(k) is None else row.get(k)) for k in fields})
        return path

    def write_plots(self):
        if not self.tools.gnuplot:
            self.skipped.append("plots: gnuplot is not installed (apt-get install gnuplot-nox)")
            return []
        terminal = self.tools.gnuplot_terminal()
        if not terminal:
            self.skipped.append("plots: this gnuplot has no PNG terminal")
            return []
        plot_dir = os.path.join(self.args.out, "plots")
        os.makedirs(plot_dir, exist_ok=True)
        made = []
        for scene in sorted({r["scene"] for r in self.rows}):
            series = []
            for mode in ("jit", "jit-adaptive", "jit-subdiv", "exe", "exe-adaptive", "exe-subdiv", "jit-generic",
                         "povray", "povray-adaptive"):
                pts = [(r["wall_s"], r["rmse"], r["flip"], r["spp"]) for r in self.rows
                       if r["scene"] == scene and r["mode"] == mode and r.get("rmse")]
                if pts:
                    dat = os.path.join(plot_dir, "%s-%s.dat" % (scene, mode))
                    with open(dat, "w") as f:
                        f.write("# wall_s rmse flip spp\n")
                        for p in pts:
                            # A subdivision rung's spp is a mean, or unknown (nan) when imaginc does not print it.
                            f.write("%g %g %g %g\n" % (p[0], p[1], p[2] if p[2] is not None else float("nan"),
                                                         p[3] if p[3] is not None else float("nan")))
                    series.append((mode, dat))
            if not series:
                continue
            png = os.path.join(plot_dir, "%s.png" % scene)
            plots = []
            for mode, dat in series:
                plots.append("'%s' using 1:2 with linespoints title '%s RMSE'" % (dat, mode))
                plots.append("'%s' using 1:3 with linespoints dashtype 2 title '%s FLIP'" % (dat, mode))
            script = "\n".join([
                "set terminal %s" % terminal,
                "set termoption noenhanced",  # scene names hold underscores
                "set output '%s'" % png,
                "set logscale xy",
                "set grid",
                "set key outside right",
                "set xlabel 'wall time of the command (s)'",
                "set ylabel 'error against the converged reference'",
                "set title \"%s: error against time (each renderer against its own converged reference)\"" % scene,
                "plot " + ", \\\n     ".join(plots), ""])
            gp = os.path.join(plot_dir, "%s.gp" % scene)
            with open(gp, "w") as f:
                f.write(script)
            r = run_measured([self.tools.gnuplot, gp], timeout=60)
            if r.ok and os.path.exists(png):
                made.append(png)
            else:
                self.notes.append("gnuplot failed on %s: %s" % (scene, r.describe()))
        return made

    def summary_lines(self):
        L = []
        add = L.append
        add("## Runs")
        add("")
        add("| scene | mode | spp | size | wall s | compile s | BVH s | render s | rays/s | peak MB | RMSE | relMSE | FLIP |")
        add("| --- | --- | ---: | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
        for r in self.rows:
            render = fmt(r.get("render_s"), 3) + ("*" if r.get("render_estimated") else "")
            spp = r["spp"]
            if r["mode"] in ("jit-adaptive", "exe-adaptive"):
                spp = "%d-%d, E %g" % (ADAPTIVE_SPP_MIN, r["spp"], r["error_target"])
                if r.get("mean_spp") is not None:
                    spp += " (%s)" % fmt(r["mean_spp"], 3)
            elif r["mode"] in ("jit-subdiv", "exe-subdiv"):
                rung = subdivision_label(r["aa_depth"], r["aa_threshold"])
                spp = rung if r.get("spp") is None else "%s (%s)" % (fmt(r["spp"], 3), rung)
            elif r["mode"] == "povray-adaptive":
                spp = "+AM2 +R%d +A%g" % (r["povray_quality"], r["error_target"])
            add("| %s | %s | %s | %dx%d | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
                r["scene"], r["mode"], spp, r["width"], r["height"], fmt(r["wall_s"], 3),
                fmt(r.get("compile_s"), 3), fmt(r.get("bvh_s"), 3), render,
                fmt_rate(r.get("rays_per_s")), fmt(r.get("peak_rss_mb"), 0), fmt(r.get("rmse")),
                fmt(r.get("relmse")), fmt(r.get("flip"))))
        add("")
        if self.tools.stats_flag:
            add("compile s, BVH s, render s and rays/s are what the run printed (imaginc %s): compile s the "
                "stages it went through (a --jit rung, which starts from imaginc's scene cache: parse, "
                "lower, evaluate and the cache load; an executable: the stages of the AOT compile that made "
                "it, link included, see Compile time); rays/s counts camera, reflected, refracted and shadow "
                "rays over the render time. Peak MB is the command's peak resident memory; POV-Ray prints no "
                "such figures." % self.tools.stats_flag)
        add("render s marked * = the command's wall time less that of the same command at 1x1 pixels "
            "(compiling, evaluating and building the BVH), where the run printed no render time.")
        add("")
        add("## Compile time")
        add("")
        add("| scene | --syntax-only s | --eval s | --jit at 1x1, compiling s | --jit at 1x1, cached s | AOT compile s | executable at 1x1 s | executable bytes |")
        add("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
        for name, i in self.compile_info.items():
            add("| %s | %s | %s | %s | %s | %s | %s | %s |" % (
                name, fmt(i.get("syntax_s"), 3), fmt(i.get("eval_s"), 3), fmt(i.get("jit_compile_s"), 3),
                fmt(i.get("jit_startup_s"), 3), fmt(i.get("aot_compile_s"), 3), fmt(i.get("exe_startup_s"), 3),
                i.get("exe_bytes", "")))
        add("")
        add("Each column is a whole command: --syntax-only reads, parses and checks; --eval also "
            "evaluates the script and builds the scene; --jit at 1x1 also compiles to native code "
            "(--no-cache: from scratch), builds the BVH and renders one pixel; cached: the same once "
            "imaginc keeps the compiled scene (its scene cache: no LLVM loaded), which is how every "
            "--jit rung of the ladders starts, and what their render s* subtracts.")
        staged = [(name, i) for name, i in self.compile_info.items() if "stat_parse" in i]
        if staged:
            stages = [("parse", "parse"), ("lower", "lower"), ("evaluate", "evaluate"),
                      ("load_back_end", "load back end"), ("prepare", "prepare"), ("emit", "emit"),
                      ("optimise", "optimise"), ("codegen", "codegen")]
            add("")
            add("Compile stages, in ms, as imaginc %s prints them: `--jit --no-cache` at 1x1 (from scratch), "
                "and the AOT compile's back end and link:" % self.tools.stats_flag)
            add("")
            add("| scene | %s | AOT optimise | AOT codegen | AOT link |" % " | ".join(label for _, label in stages))
            add("| --- |%s ---: | ---: | ---: |" % (" ---: |" * len(stages)))
            ms = lambda v: fmt(v * 1e3 if v is not None else None, 3)
            for name, i in staged:
                # An AOT compile served by the module cache neither optimises nor generates code.
                cached = "aot_stat_module_cache_lookup" in i
                add("| %s | %s | %s | %s | %s |" % (
                    name, " | ".join(ms(i.get("stat_" + key)) for key, _ in stages),
                    "cached" if cached else ms(i.get("aot_stat_optimise")),
                    "cached" if cached else ms(i.get("aot_stat_codegen")), ms(i.get("aot_stat_link"))))
        if any(r["mode"] == "jit-generic" for r in self.rows):
            add("")
            add("## Specialisation (`--no-specialize`)")
            add("")
            add("| scene | spp | specialised wall s | generic wall s | ratio | specialised render s | generic render s | ratio | same pixels |")
            add("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | --- |")
            for g in [r for r in self.rows if r["mode"] == "jit-generic"]:
                spec = [r for r in self.rows if r["scene"] == g["scene"] and r["mode"] == "jit" and r["spp"] == g["spp"]]
                if not spec:
                    continue
                sp = spec[0]
                ratio = g["render_s"] / sp["render_s"] if g.get("render_s") and sp.get("render_s") else None
                add("| %s | %d | %s | %s | %s | %s | %s | %s | %s |" % (
                    g["scene"], g["spp"], fmt(sp["wall_s"]), fmt(g["wall_s"]), fmt(g["wall_s"] / sp["wall_s"], 3),
                    fmt(sp.get("render_s")), fmt(g.get("render_s")), fmt(ratio, 3),
                    {True: "yes", False: "no", None: "-"}[g.get("same_as_jit")]))
            add("")
            add("ratio = generic / specialised: above 1, specialisation pays. Wall times include compiling; "
                "render times are %s." % ("the renders' own (imaginc %s)" % self.tools.stats_flag
                                          if self.tools.stats_flag else
                                          "the wall time less that of the same command at 1x1 pixels"))
        if self.race:
            add("")
            add("## The race against POV-Ray (time to RMSE %.2f against each one's own reference)" % RACE_TARGET_RMSE)
            add("")
            add("Each renderer's best time over its sampling modes (uniform, adaptive or, for imaginc, "
                "subdivision ladder):")
            add("")
            add("| scene | imaginc --jit s | from | executable s | from | POV-Ray s | from | POV-Ray / imaginc --jit "
                "| POV-Ray / executable |")
            add("| --- | ---: | --- | ---: | --- | ---: | --- | ---: | ---: |")

            def cell(c):
                mode, t, how = c
                return fmt(t, 3), ("%s, %s" % (mode, how)) if t else "not reached"

            for r in self.race:
                add("| %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
                    (r["scene"],) + cell(r["imaginc"]) + cell(r["exe"]) + cell(r["povray"]) +
                    (fmt(r["ratio"], 3), fmt(r.get("exe_ratio"), 3))))
            add("")
            add("Every mode's time (s) to RMSE %.2f:" % RACE_TARGET_RMSE)
            add("")
            add("| scene | imaginc uniform | imaginc adaptive | imaginc subdivision | executable uniform "
                "| executable adaptive | executable subdivision | POV-Ray uniform | POV-Ray adaptive |")
            add("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
            keys = RACE_MODES["imaginc"] + RACE_MODES["exe"] + RACE_MODES["povray"]
            for r in self.race:
                m = r["modes"]
                add("| %s | %s |" % (r["scene"], " | ".join(
                    "%s%s" % (fmt(m[k][1], 3), " (extrapolated)" if m[k][2] == "extrapolated" else "")
                    if k in m else "-" for k in keys)))
            add("")
            add("Times are whole commands (imaginc --jit: compiling included; the executable: rendering only; "
                "POV-Ray: parsing included)%s, interpolated in log-log along each mode's time-error front "
                "(its rungs sorted by time, less those a faster rung beats on error: the fastest rung that reaches "
                "the target and the front's rung before it), extrapolated along the front's last two rungs when "
                "none gets there. Uniform: imaginc --spp %s, "
                "POV-Ray +A0.0 +AM1 grids %s. Adaptive, one setting for every scene: imaginc --spp-min %d "
                "--spp-max %d --error E for E in %s; POV-Ray +AM2 +A%g +J, recursion depth +R in %s. "
                "Subdivision, one setting for every scene: imaginc --aa-depth D --aa-threshold T "
                "(pixel corners shared, a square split in four where its corners differ by more than T, "
                "down to D levels: the scheme of POV-Ray's +AM2) for D:T in %s. "
                "Target (issue 7): POV-Ray / imaginc at least 3, at least 10 on textures." % (
                    ", each the fastest of %d runs" % self.args.repeat if self.args.repeat > 1 else "",
                    ",".join(map(str, self.args.ladder)), ",".join(map(str, self.args.povray_ladder)),
                    ADAPTIVE_SPP_MIN, ADAPTIVE_SPP_MAX, ",".join("%g" % e for e in self.args.adaptive_ladder) or "none",
                    POVRAY_ADAPTIVE_THRESHOLD, ",".join(map(str, self.args.povray_adaptive_ladder)) or "none",
                    format_subdivision_ladder(self.args.subdivision_ladder) or "none"))
            nets = [r for r in self.race if r.get("net")]
            if nets:
                add("")
                add("The same race without each command's start: imaginc's rungs less the wall time of the same "
                    "command at 1x1 pixels (the script, the scene and its BVH built, one pixel); POV-Ray's trace "
                    "time as its own statistics give it (parsing and bounding left out likewise); then the time "
                    "to RMSE %.2f as above:" % RACE_TARGET_RMSE)
                add("")
                add("| scene | imaginc --jit at 1x1 s | executable at 1x1 s | POV-Ray at 1x1 s | imaginc --jit s "
                    "| executable s | POV-Ray s | POV-Ray / imaginc --jit | POV-Ray / executable |")
                add("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
                for r in nets:
                    n, st = r["net"], r["starts"]
                    add("| %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
                        r["scene"], fmt(st.get("jit"), 3), fmt(st.get("exe"), 3), fmt(st.get("povray"), 3),
                        fmt(n["imaginc"][1], 3), fmt(n["exe"][1], 3), fmt(n["povray"][1], 3),
                        fmt(n["ratio"], 3), fmt(n.get("exe_ratio"), 3)))
                add("")
                add("At 1x1: imaginc --jit starts, loads the cached compiled scene, evaluates the script and "
                    "builds the scene; the executable starts and loads its scene; POV-Ray starts, parses the scene "
                    "and passes messages between its front end and its renderer on timed waits of up to 50 ms, "
                    "most of its command on a small scene. Those waits overlap its rendering, so its 1x1 time "
                    "is not subtracted: its statistics are used instead. imaginc's times still include writing "
                    "the picture. The ratios of this table compare sampling and tracing; the issue's target is "
                    "stated on whole commands, the table before.")
            ordered = [r for r in self.race if r.get("in_order")]
            if ordered:
                add("")
                add("The same rungs read in each ladder's order instead (the first rung to reach RMSE %.2f and the "
                    "rung listed before it, however their times compare; the benchmark's reading until session 13, "
                    "which ignores a faster rung of lower error listed earlier):" % RACE_TARGET_RMSE)
                add("")
                add("| scene | imaginc --jit s | executable s | POV-Ray s | POV-Ray / imaginc --jit | POV-Ray / executable |")
                add("| --- | ---: | ---: | ---: | ---: | ---: |")
                for r in ordered:
                    o = r["in_order"]
                    add("| %s | %s | %s | %s | %s | %s |" % (r["scene"], fmt(o["imaginc"][1], 3), fmt(o["exe"][1], 3),
                                                           fmt(o["povray"][1], 3), fmt(o["ratio"], 3),
                                                           fmt(o.get("exe_ratio"), 3)))
        if self.scaling:
            add("")
            add("## Time per ray against object count (1 spp, %dx%d)" % tuple(self.args.size))
            add("")
            add("| objects | --jit wall s | of which at 1x1 s | render s | ns per primary ray | peak MB |")
            add("| ---: | ---: | ---: | ---: | ---: | ---: |")
            for s in self.scaling:
                add("| %d | %s | %s | %s | %s | %s |" % (s["objects"], fmt(s["wall_s"], 3), fmt(s["startup_s"], 3),
                                                       fmt(s["render_s"], 3), fmt(s["ns_per_primary"], 0),
                                                       fmt(s["peak_rss_mb"], 0)))
        if self.skipped:
            add("")
            add("## Skipped")
            add("")
            for s in self.skipped:
                add("- " + s)
        if self.failures:
            add("")
            add("## FAILED product commands")
            add("")
            for s in self.failures:
                add("- " + s.replace("\n", " "))
        for n in self.notes:
            add("")
            add("Note: " + n)
        return L


def scaling_scene(side):
    """A side x side grid of spheres of constant size, the camera framing the
    grid whatever its size, so that the picture (and the rays' share of hits)
    stays the same and only the object count changes."""
    spacing = 1.0
    extent = side * spacing
    return """// Generated by bench/run_bench.py: %d x %d spheres.
camera { [0, %g, %g], [0, 0, 0], focal 0.05 }
background { (0.5, 0.6, 0.8) }
ambient_light { (1, 1, 1), 0.2 }
distant_light { (1, 1, 1), 0.8, [-0.5, 0.7, -1] }
for (i, 0, %d, 1)
{
  for (j, 0, %d, 1)
  {
    sphere { [(i - %g) * %g, (j - %g) * %g, 0], %g }
  }
}
""" % (side, side, -1.6 * extent, 1.2 * extent, side - 1, side - 1,
       (side - 1) / 2.0, spacing, (side - 1) / 2.0, spacing, 0.4 * spacing)


def fmt(v, digits=4):
    """A number for the tables: `digits` significant digits (0: an integer)."""
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "-"
    if isinstance(v, (bool, int)):
        return str(v)
    if digits == 0:
        return "%.0f" % v
    return "%.*g" % (digits, v)


def describe_row(row):
    """A run's console line: its time, compile stages, BVH, render, peak
    memory, rays per second and errors."""
    return ("%8.3f s  compile %s  bvh %s  render %s%s  peak %s MB  %s rays/s  rmse %s  relmse %s  flip %s" % (
        row["wall_s"], fmt(row.get("compile_s"), 3), fmt(row.get("bvh_s"), 3), fmt(row.get("render_s"), 3),
        "*" if row.get("render_estimated") else "", fmt(row.get("peak_rss_mb"), 0),
        fmt_rate(row.get("rays_per_s")), fmt(row.get("rmse")), fmt(row.get("relmse")), fmt(row.get("flip"))))


def fmt_rate(v):
    if not v:
        return "-"
    return "%.2fM" % (v / 1e6)


def machine_description():
    cpu = platform.processor() or ""
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    mem = ""
    try:
        with open("/proc/meminfo") as f:
            kb = int(f.readline().split()[1])
            mem = "%.1f GiB" % (kb / 1048576.0)
    except (OSError, ValueError, IndexError):
        pass
    try:
        load = "%.2f" % os.getloadavg()[0]
    except OSError:
        load = "?"
    return "%s, %d logical CPUs, %s memory, %s %s; load average at start %s" % (
        cpu or "unknown CPU", os.cpu_count() or 0, mem, platform.system(), platform.release(), load)


def parse_size(text):
    m = re.fullmatch(r"(\d+)x(\d+)", text)
    if not m:
        raise argparse.ArgumentTypeError("expected WIDTHxHEIGHT")
    return int(m.group(1)), int(m.group(2))


def parse_ints(text):
    try:
        values = [int(float(v)) for v in text.split(",") if v.strip()]
    except ValueError:
        raise argparse.ArgumentTypeError("expected numbers separated by commas")
    if not values or min(values) < 1:
        raise argparse.ArgumentTypeError("expected positive numbers")
    return values


def parse_floats(text):
    try:
        values = [float(v) for v in text.split(",") if v.strip()]
    except ValueError:
        raise argparse.ArgumentTypeError("expected numbers separated by commas")
    if not values or min(values) <= 0 or not all(math.isfinite(v) for v in values):
        raise argparse.ArgumentTypeError("expected positive numbers")
    return values


def parse_subdivision_ladder(text):
    """'D:T,D:T,...' into [(D, T)]: D a whole number from 1 to
    SUBDIVISION_MAX_DEPTH, T a positive finite number (imaginc's own limits,
    checked here so that a typo fails before the first render)."""
    rungs = []
    for item in text.split(","):
        if not item.strip():
            continue
        parts = item.split(":")
        if len(parts) != 2:
            raise argparse.ArgumentTypeError("expected DEPTH:THRESHOLD pairs separated by commas, not '%s'" % item)
        try:
            depth, threshold = int(parts[0]), float(parts[1])
        except ValueError:
            raise argparse.ArgumentTypeError("expected DEPTH:THRESHOLD pairs separated by commas, not '%s'" % item)
        if not 1 <= depth <= SUBDIVISION_MAX_DEPTH:
            raise argparse.ArgumentTypeError("a depth is from 1 to %d, not %d" % (SUBDIVISION_MAX_DEPTH, depth))
        if not (threshold > 0 and math.isfinite(threshold)):
            raise argparse.ArgumentTypeError("a threshold is a positive number, not '%s'" % parts[1])
        rungs.append((depth, threshold))
    if not rungs:
        raise argparse.ArgumentTypeError("expected at least one DEPTH:THRESHOLD pair")
    return rungs


def format_subdivision_ladder(rungs):
    return ",".join("%d:%g" % r for r in rungs)


def parse_scaling(text):
    return [] if text.strip() == "0" else parse_ints(text)


def parse_args(argv=None):
    """The command line, with the defaults that depend on --smoke filled in
    (apart from main so that the tests can read the ladders it sets)."""
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--smoke", action="store_true",
                   help="smallest sizes of everything, in well under a minute (the CTest test)")
    p.add_argument("--build-dir", default=os.environ.get("BUILD_DIR", os.path.join(ROOT, "build")),
                   help="where imaginc and imgcompare were built (default: build/)")
    p.add_argument("--out", help="output folder (default: build/bench, or build/bench-smoke)")
    p.add_argument("--scenes", help="comma-separated scene names (default: the whole suite)")
    p.add_argument("--size", type=parse_size, help="picture size (default 640x480; smoke 32x24)")
    p.add_argument("--ladder", type=parse_ints, help="samples per pixel (default 1,4,16; smoke 1,2)")
    p.add_argument("--repeat", type=int, default=1,
                   help="run every rung (both renderers) this many times and keep the fastest (default 1)")
    p.add_argument("--ref-factor", type=int, default=16, help="reference spp = this x the largest rung (>= 16)")
    p.add_argument("--threads", type=int, default=0, help="render threads (default: every core)")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--ref-seed", type=int, default=7919, help="seed of references (independent of the runs')")
    p.add_argument("--no-exe", action="store_true", help="skip the compiled executables")
    p.add_argument("--no-generic", action="store_true", help="skip the --no-specialize runs")
    p.add_argument("--generic-spp", type=int, help="sample count of the --no-specialize run (default: the largest rung)")
    p.add_argument("--no-race", action="store_true", help="skip the POV-Ray race")
    p.add_argument("--race-size", type=parse_size, help="size of the race (default 640x480; smoke 32x24)")
    p.add_argument("--povray-ladder", type=parse_ints, help="POV-Ray antialiasing grids (default 1,2,3,4; smoke 1,2)")
    p.add_argument("--adaptive-ladder", type=parse_floats,
                   help="error targets E of imaginc's adaptive runs (--spp-min %d --spp-max %d --error E; "
                   "default 0.08,0.04,0.02,0.01; smoke 0.08)" % (ADAPTIVE_SPP_MIN, ADAPTIVE_SPP_MAX))
    p.add_argument("--no-adaptive", action="store_true", help="skip both renderers' adaptive ladders")
    p.add_argument("--subdivision-ladder", type=parse_subdivision_ladder,
                   help="DEPTH:THRESHOLD rungs of imaginc's antialiasing by subdivision (--aa-depth D "
                   "--aa-threshold T; default %s; smoke %s)" % (format_subdivision_ladder(SUBDIVISION_LADDER),
                                                                format_subdivision_ladder(SUBDIVISION_SMOKE_LADDER)))
    p.add_argument("--no-subdivision", action="store_true", help="skip imaginc's subdivision ladder")
    p.add_argument("--povray-adaptive-ladder", type=parse_ints,
                   help="recursion depths of POV-Ray's adaptive runs (+AM2 +A%g +RN; default 2,3,4; smoke 2)"
                   % POVRAY_ADAPTIVE_THRESHOLD)
    p.add_argument("--povray-ref-quality", type=int, help="grid of POV-Ray's reference (at least 4 x the largest grid, so 16 x its samples)")
    p.add_argument("--scaling", type=parse_scaling, help="object counts of the time-per-ray series "
                   "(default 1000,10000,100000,1000000; smoke 100,1000; 0 to skip)")
    p.add_argument("--refresh-references", action="store_true", help="re-render cached references")
    p.add_argument("--timeout", type=float, default=600, help="seconds a single render may take")
    p.add_argument("--results-md", help="write the summary as Markdown here (tools/bench.sh: bench/RESULTS.md)")
    args = p.parse_args(argv)

    smoke = args.smoke
    args.size = args.size or ((32, 24) if smoke else (640, 480))
    args.ladder = args.ladder or ([1, 2] if smoke else [1, 4, 16])
    args.ref_factor = max(16, args.ref_factor)
    args.generic_spp = args.generic_spp or max(args.ladder)
    args.race_size = args.race_size or args.size
    args.povray_ladder = args.povray_ladder or ([1, 2] if smoke else [1, 2, 3, 4])
    args.adaptive_ladder = [] if args.no_adaptive else (args.adaptive_ladder or
                                                        ([0.08] if smoke else [0.08, 0.04, 0.02, 0.01]))
    args.subdivision_ladder = [] if args.no_subdivision else (
        args.subdivision_ladder or list(SUBDIVISION_SMOKE_LADDER if smoke else SUBDIVISION_LADDER))
    args.povray_adaptive_ladder = [] if args.no_adaptive else (args.povray_adaptive_ladder or
                                                               ([2] if smoke else [2, 3, 4]))
    # POV-Ray's reference, like imaginc's, takes at least 16 x the samples of
    # the largest rung: a grid 4 x as fine.
    args.povray_ref_quality = max(args.povray_ref_quality or 0, 4 * max(args.povray_ladder))
    if args.scaling is None:
        args.scaling = [100, 1000] if smoke else [1000, 10000, 100000, 1000000]
    args.out = os.path.abspath(args.out or os.path.join(args.build_dir, "bench-smoke" if smoke else "bench"))
    if smoke:
        args.timeout = min(args.timeout, 120)
    return args


def main(argv=None):
    args = parse_args(argv)
    smoke = args.smoke
    tools = Tools(os.path.abspath(args.build_dir))
    for tool, target in ((tools.imaginc, "imaginc"), (tools.imgcompare, "imgcompare")):
        if not os.access(tool, os.X_OK):
            print("run_bench: %s is not built (ninja -C %s %s)" % (tool, args.build_dir, target), file=sys.stderr)
            return 1
    tools.probe_imaginc()
    if not tools.stats_flag:
        print("run_bench: imaginc --help lists no --stats/--time option: the whole commands are timed", flush=True)

    names = set(args.scenes.split(",")) if args.scenes else None
    font_dir = find_font_dir()
    scenes = load_suite(names, font_dir)
    if names and len(scenes) != len(names):
        print("run_bench: unknown scene among %s" % sorted(names), file=sys.stderr)
        return 1

    bench = Bench(args, tools)
    if smoke:
        for s in scenes:
            if s.get("smoke") is False:
                bench.skipped.append("%s: not in the smoke run" % s["name"])
        scenes = [s for s in scenes if s.get("smoke") is not False]
        for s in scenes:
            if s.get("smoke_substitute"):
                s["path"] = bench.smaller_copy(s)
    started = time.time()
    machine = machine_description()
    try:
        for scene in scenes:
            bench.run_scene(scene)
        if not args.no_race:
            bench.run_race(scenes)
        bench.run_scaling()
    except KeyboardInterrupt:
        bench.notes.append("interrupted")
    bench.check_figures()
    csv_path = bench.write_csv()
    plots = bench.write_plots()
    elapsed = time.time() - started

    lines = bench.summary_lines()
    print()
    print("\n".join(lines))
    print()
    print("CSV: %s" % csv_path)
    for png in plots:
        print("plot: %s" % png)
    print("benchmark took %.1f s" % elapsed)

    if args.results_md:
        write_results_md(args, tools, machine, lines, plots, elapsed, argv)

    if bench.failures:
        print("run_bench: %d product command(s) failed" % len(bench.failures), file=sys.stderr)
        return 1
    return 0


def write_results_md(args, tools, machine, lines, plots, elapsed, argv):
    md_dir = os.path.dirname(os.path.abspath(args.results_md))
    plot_dir = os.path.join(md_dir, "results")
    os.makedirs(plot_dir, exist_ok=True)
    copied = []
    for png in plots:
        dest = os.path.join(plot_dir, os.path.basename(png))
        shutil.copyfile(png, dest)
        copied.append(os.path.relpath(dest, md_dir))
    shutil.copyfile(os.path.join(args.out, "bench.csv"), os.path.join(plot_dir, "bench.csv"))
    cmd = "tools/bench.sh" + ("" if not (argv or sys.argv[1:]) else " " + " ".join(argv or sys.argv[1:]))
    head = ["# Benchmark results", "",
            "Printed by `%s` (bench/run_bench.py) on %s." % (cmd, time.strftime("%Y-%m-%d %H:%M %Z")), "",
            "- Machine: %s" % machine,
            "- imaginc: %s" % (tools.version or "?"),
            "- Pictures %dx%d, samples per pixel %s, references at %d x the largest; threads: %s" % (
                args.size[0], args.size[1], ",".join(map(str, args.ladder)), args.ref_factor,
                args.threads or "every core"),
            "- Errors against each scene's converged reference: RMSE and relMSE (epsilon 0.01) on display "
            "values in [0, 1], LDR-FLIP at 67 pixels per degree (bench/metrics).",
            "- Whole run: %.0f s. Raw figures: [results/bench.csv](results/bench.csv)." % elapsed, ""]
    tail = ["", "## Plots", ""] + ["![%s](%s)" % (os.path.basename(c), c) for c in copied]
    with open(args.results_md, "w") as f:
        f.write("\n".join(head + lines + by_hand_sections(md_dir) + tail) + "\n")


def by_hand_sections(md_dir):
    """The sections of RESULTS.md measured by hand (RESULTS-by-hand.md beside it), so that
    regenerating the file keeps them: its lines after a blank one, or nothing."""
    path = os.path.join(md_dir, "RESULTS-by-hand.md")
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return [""] + f.read().rstrip("\n").split("\n")


if __name__ == "__main__":
    sys.exit(main())
