#!/usr/bin/env python3
"""Unit tests of run_bench.py's own logic (the CTest test bench_logic):
reading a compiler breakdown, the time to reach an error, and the race's
sampling modes (each renderer's uniform and adaptive ladders, imaginc's
subdivision ladder, the best of them), and --repeat keeping the fastest run."""
import math
import os
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import run_bench  # noqa: E402


class TimeToReach(unittest.TestCase):
    def test_interpolates_in_log_log(self):
        # Error halves when time quadruples (RMSE ~ 1/sqrt(spp)): 0.01 lies
        # halfway in log between 0.02 at 1 s and 0.005 at 16 s, i.e. at 4 s.
        t, how = run_bench.time_to_reach([(1, 0.02), (16, 0.005)], 0.01)
        self.assertEqual(how, "interpolated")
        self.assertAlmostEqual(t, 4.0, places=9)

    def test_first_rung_already_there(self):
        self.assertEqual(run_bench.time_to_reach([(2, 0.004), (8, 0.002)], 0.01), (2, "measured"))

    def test_extrapolates_along_the_last_two_rungs(self):
        t, how = run_bench.time_to_reach([(1, 0.08), (4, 0.04)], 0.01)
        self.assertEqual(how, "extrapolated")
        self.assertAlmostEqual(t, 64.0, places=6)

    def test_a_slower_rung_before_the_crossing_is_not_interpolated_from(self):
        # Subdivision rungs are ordered by setting, not by time: 2:0.3 may cost
        # less than 1:0.1. A line from a slower miss to a faster hit would put
        # the target above a time measured reaching it (here 1.5 s).
        self.assertEqual(run_bench.time_to_reach([(2.0, 0.02), (1.5, 0.008)], 0.01), (1.5, "measured"))
        self.assertEqual(run_bench.time_to_reach_in_order([(2.0, 0.02), (1.5, 0.008)], 0.01), (1.5, "measured"))

    def test_the_front_drops_rungs_a_faster_one_beats(self):
        # (4, 0.005) is beaten by (2, 0.004): sorted by time the front is
        # (1, 0.02), (2, 0.004), and equal times keep the lower error.
        self.assertEqual(run_bench.time_error_front([(1.0, 0.02), (4.0, 0.005), (2.0, 0.004)]),
                         [(1.0, 0.02), (2.0, 0.004)])
        self.assertEqual(run_bench.time_error_front([(0.13, 0.0115), (0.13, 0.0102), (0.16, 0.0093), (0.2, None)]),
                         [(0.13, 0.0102), (0.16, 0.0093)])
        self.assertEqual(run_bench.time_error_front([(1, 0.01), (2, 0.01)]), [(1, 0.01)])

    def test_the_crossing_is_on_the_front_not_in_ladder_order(self):
        pts = [(1.0, 0.02), (4.0, 0.005), (2.0, 0.004)]
        # Along the front: between (1, 0.02) and (2, 0.004), at 2^(ln 2 / ln 5).
        t, how = run_bench.time_to_reach(pts, 0.01)
        self.assertEqual(how, "interpolated")
        self.assertAlmostEqual(t, 2 ** (math.log(2) / math.log(5)), places=9)
        # In ladder order: the first rung to get there, 4 s, and the one listed before it.
        t, how = run_bench.time_to_reach_in_order(pts, 0.01)
        self.assertEqual(how, "interpolated")
        self.assertAlmostEqual(t, 2.0, places=9)
        # A rung listed later that is faster and misses still bounds the crossing from below.
        t, how = run_bench.time_to_reach([(0.16, 0.0093), (0.13, 0.0102), (0.13, 0.0115)], 0.01)
        self.assertEqual(how, "interpolated")
        self.assertTrue(0.13 < t < 0.16)

    def test_no_convergence_gives_nothing(self):
        self.assertEqual(run_bench.time_to_reach([(1, 0.05), (4, 0.06)], 0.01), (None, None))
        self.assertEqual(run_bench.time_to_reach([], 0.01), (None, None))
        self.assertEqual(run_bench.time_to_reach([(1, None)], 0.01), (None, None))


class RaceModes(unittest.TestCase):
    def test_best_is_the_fastest_mode_that_got_there(self):
        self.assertEqual(run_bench.race_best([("uniform", 1.2, "interpolated"), ("adaptive", 0.7, "measured")]),
                         ("adaptive", 0.7, "measured"))
        self.assertEqual(run_bench.race_best([("uniform", 1.2, "interpolated"), ("adaptive", None, None)]),
                         ("uniform", 1.2, "interpolated"))
        self.assertEqual(run_bench.race_best([("uniform", None, None)]), (None, None, None))

    def test_a_guess_past_the_ladder_loses_to_a_measured_time(self):
        self.assertEqual(run_bench.race_best([("uniform", 1.5, "interpolated"), ("adaptive", 0.4, "extrapolated")]),
                         ("uniform", 1.5, "interpolated"))
        self.assertEqual(run_bench.race_best([("uniform", 1.5, "extrapolated"), ("adaptive", 0.4, "extrapolated")]),
                         ("adaptive", 0.4, "extrapolated"))

    def test_adaptive_settings_are_one_for_every_scene(self):
        self.assertEqual(run_bench.adaptive_args(0.02),
                         ["--spp-min", "2", "--spp-max", "64", "--error", "0.02"])
        self.assertEqual(run_bench.povray_sampling_args(3, adaptive_depth=2), ["+A0.3", "+AM2", "+R2", "+J"])

    def test_povray_uniform_grids(self):
        self.assertEqual(run_bench.povray_sampling_args(1), ["-A"])
        self.assertEqual(run_bench.povray_sampling_args(4), ["+A0.0", "+AM1", "+R4", "+J"])

    def test_error_ladders_are_positive_numbers(self):
        self.assertEqual(run_bench.parse_floats("0.08, 0.04,0.01"), [0.08, 0.04, 0.01])
        for bad in ("0", "-0.1", "x", "", "nan"):
            with self.assertRaises(Exception):
                run_bench.parse_floats(bad)


class Subdivision(unittest.TestCase):
    def test_ladder_parsing(self):
        self.assertEqual(run_bench.parse_subdivision_ladder("1:0.1, 2:0.3,3:0.05"),
                         [(1, 0.1), (2, 0.3), (3, 0.05)])
        self.assertEqual(run_bench.parse_subdivision_ladder("6:1"), [(6, 1.0)])
        for bad in ("", "2", "2:", ":0.1", "0:0.1", "7:0.1", "2.5:0.1", "x:0.1", "2:0", "2:-0.1",
                    "2:nan", "2:inf", "2:0.1:3", "2:0.1,3"):
            with self.assertRaises(Exception, msg=bad):
                run_bench.parse_subdivision_ladder(bad)

    def test_ladder_defaults_and_options(self):
        self.assertEqual(run_bench.parse_args([]).subdivision_ladder,
                         [(1, 0.1), (2, 0.3), (2, 0.2), (2, 0.1), (3, 0.1)])
        self.assertEqual(run_bench.parse_args(["--smoke"]).subdivision_ladder, [(1, 0.3)])
        self.assertEqual(run_bench.parse_args(["--subdivision-ladder", "4:0.05"]).subdivision_ladder, [(4, 0.05)])
        self.assertEqual(run_bench.parse_args(["--no-subdivision"]).subdivision_ladder, [])
        # Skipping the adaptive ladders leaves subdivision alone, and the other way round.
        a = run_bench.parse_args(["--no-adaptive"])
        self.assertEqual((a.adaptive_ladder, len(a.subdivision_ladder)), ([], 5))
        self.assertEqual(run_bench.parse_args(["--no-subdivision"]).adaptive_ladder, [0.08, 0.04, 0.02, 0.01])
        self.assertEqual(run_bench.format_subdivision_ladder(run_bench.SUBDIVISION_LADDER),
                         "1:0.1,2:0.3,2:0.2,2:0.1,3:0.1")

    def test_rung_options(self):
        self.assertEqual(run_bench.subdivision_args(3, 0.1), ["--aa-depth", "3", "--aa-threshold", "0.1"])
        self.assertEqual(run_bench.subdivision_label(2, 0.25), "D2 T0.25")

    def modes(self, **times):
        """Every race mode not reached, but those given as key=(time, how)."""
        kinds = dict(jit="uniform", exe="uniform", povray="uniform", jit_adaptive="adaptive",
                     exe_adaptive="adaptive", povray_adaptive="adaptive", jit_subdiv="subdivision",
                     exe_subdiv="subdivision")
        return {k: (kind,) + times.get(k, (None, None)) for k, kind in kinds.items()}

    def test_race_picks_subdivision_when_fastest(self):
        e = run_bench.race_entry("csg", self.modes(jit=(1.2, "interpolated"), jit_adaptive=(0.9, "interpolated"),
                                                   jit_subdiv=(0.5, "measured"), exe=(1.0, "interpolated"),
                                                   exe_subdiv=(0.3, "interpolated"), povray=(2.0, "interpolated"),
                                                   povray_adaptive=(1.5, "interpolated")))
        self.assertEqual(e["imaginc"], ("subdivision", 0.5, "measured"))
        self.assertEqual(e["exe"], ("subdivision", 0.3, "interpolated"))
        self.assertEqual(e["povray"], ("adaptive", 1.5, "interpolated"))
        self.assertAlmostEqual(e["ratio"], 3.0)
        self.assertAlmostEqual(e["exe_ratio"], 5.0)

    def test_race_keeps_a_faster_other_mode_and_distrusts_extrapolation(self):
        e = run_bench.race_entry("w", self.modes(jit=(0.6, "interpolated"), jit_subdiv=(0.8, "interpolated"),
                                                 exe_adaptive=(0.7, "interpolated"),
                                                 exe_subdiv=(0.2, "extrapolated"), povray=(2.1, "measured")))
        self.assertEqual(e["imaginc"], ("uniform", 0.6, "interpolated"))
        self.assertEqual(e["exe"], ("adaptive", 0.7, "interpolated"))
        self.assertAlmostEqual(e["ratio"], 3.5)

    def test_less_start_subtracts_and_drops_rungs_within_the_noise(self):
        pts = [(1.0, 0.02), (0.71, 0.03), (2.5, 0.01), (None, 0.5)]
        self.assertEqual(run_bench.less_start(pts, 0.7), [(1.0 - 0.7, 0.02), (2.5 - 0.7, 0.01)])
        self.assertEqual(run_bench.less_start(pts, None), [])
        self.assertEqual(run_bench.less_start(pts, 0), [])
        # Less the start, the same crossing: 0.3 s at 0.02, 1.8 s at 0.01.
        t, how = run_bench.time_to_reach(run_bench.less_start(pts, 0.7), 0.01)
        self.assertEqual(how, "interpolated")
        self.assertAlmostEqual(t, 1.8)

    def test_povray_own_seconds(self):
        text = ("  Parse Time:       0 hours  0 minutes  0 seconds (0.005 seconds)\n"
                "  Bounding Time:    0 hours  0 minutes  0 seconds (0.001 seconds)\n"
                "Render Time:\n  Photon Time:      No photons\n  Radiosity Time:   No radiosity\n"
                "  Trace Time:       0 hours  0 minutes  1 seconds (1.134 seconds)\n"
                "              using 2 thread(s) with 2.201 CPU-seconds total\n")
        self.assertAlmostEqual(run_bench.povray_own_seconds(text), 1.134)   # trace only
        self.assertIsNone(run_bench.povray_own_seconds("  Parse Time: 0 hours (0.005 seconds)\n"))

    def test_net_race_table(self):
        with tempfile.TemporaryDirectory() as out:
            args = run_bench.parse_args(["--out", out, "--no-adaptive"])
            bench = run_bench.Bench(args, run_bench.Tools(out))
            e = run_bench.race_entry("tex", self.modes(jit=(0.3, "interpolated"), povray=(1.3, "interpolated")))
            e["net"] = run_bench.race_entry("tex", self.modes(jit=(0.28, "interpolated"),
                                                              povray=(0.6, "interpolated")))
            e["starts"] = dict(jit=0.02, exe=None, povray=0.7)
            bench.race.append(e)
            text = "\n".join(bench.summary_lines())
        self.assertIn("The same race without each command's start", text)
        self.assertIn("| tex | 0.02 | - | 0.7 | 0.28 | - | 0.6 | 2.14 | - |", text)

    def test_race_without_the_executable_or_subdivision(self):
        modes = self.modes(jit=(1.0, "interpolated"), povray=(2.0, "interpolated"))
        del modes["jit_subdiv"], modes["exe_subdiv"]
        e = run_bench.race_entry("s", modes)
        self.assertEqual(e["imaginc"], ("uniform", 1.0, "interpolated"))
        self.assertEqual(e["exe"], (None, None, None))
        self.assertIsNone(e["exe_ratio"])

    def test_tables_show_the_rung_and_every_mode(self):
        with tempfile.TemporaryDirectory() as out:
            args = run_bench.parse_args(["--out", out, "--no-adaptive"])
            bench = run_bench.Bench(args, run_bench.Tools(out))
            bench.add_row(scene="csg", mode="exe-subdiv", spp=None, aa_depth=3, aa_threshold=0.1, width=64,
                          height=48, wall_s=0.25, rmse=0.009, relmse=0.1, flip=0.02)
            bench.add_row(scene="csg", mode="jit-subdiv", spp=1.37, aa_depth=2, aa_threshold=0.2, width=64,
                          height=48, wall_s=0.5, rmse=0.012, relmse=0.1, flip=0.03)
            bench.race.append(run_bench.race_entry("csg", self.modes(
                jit=(1.2, "interpolated"), jit_subdiv=(0.5, "interpolated"), exe_subdiv=(0.4, "extrapolated"),
                povray=(2.0, "interpolated"))))
            text = "\n".join(bench.summary_lines())
            csv_path = bench.write_csv()
            with open(csv_path) as f:
                header = f.readline().strip().split(",")
                first = f.readline().strip().split(",")
        self.assertIn("| scene | mode | spp | size | wall s | compile s | BVH s | render s | rays/s |", text)
        self.assertIn("| csg | exe-subdiv | D3 T0.1 |", text)
        self.assertIn("| csg | jit-subdiv | 1.37 (D2 T0.2) |", text)
        self.assertIn("imaginc subdivision | executable uniform | executable adaptive | executable subdivision", text)
        # The best: --jit from subdivision; the executable has only an extrapolated time, shown as such.
        self.assertIn("| csg | 0.5 | subdivision, interpolated | 0.4 | subdivision, extrapolated | 2 |", text)
        self.assertIn("| csg | 1.2 | - | 0.5 | - | - | 0.4 (extrapolated) | 2 | - |", text)
        self.assertIn("Subdivision, one setting for every scene: imaginc --aa-depth D --aa-threshold T", text)
        self.assertIn("for D:T in 1:0.1,2:0.3,2:0.2,2:0.1,3:0.1.", text)
        row = dict(zip(header, first))
        self.assertEqual((row["mode"], row["aa_depth"], row["aa_threshold"], row["spp"]), ("exe-subdiv", "3", "0.1", ""))


    def test_a_run_without_its_figures_fails_when_imaginc_has_stats(self):
        with tempfile.TemporaryDirectory() as out:
            bench = run_bench.Bench(run_bench.parse_args(["--out", out]), run_bench.Tools(out))
            bench.tools.stats_flag = "--stats"
            bench.add_row(scene="a", mode="jit", spp=1, render_s=0.1, bvh_s=0.01, rays_per_s=5e6)
            bench.add_row(scene="b", mode="exe", spp=1, render_s=0.1, render_estimated=True, bvh_s=None,
                          rays_per_s=None)
            bench.add_row(scene="b", mode="povray", spp=1)
            bench.check_figures()
            self.assertEqual(len(bench.failures), 1)
            self.assertIn("b exe: no bvh_s, rays_per_s, render_s (estimated)", bench.failures[0])
            bench.tools.stats_flag = None
            bench.failures = []
            bench.check_figures()
            self.assertEqual(bench.failures, [])


class Repeat(unittest.TestCase):
    """--repeat N: a rung is the fastest of N runs, or its first failure."""

    def bench(self, repeat):
        import types
        return types.SimpleNamespace(args=types.SimpleNamespace(repeat=repeat))

    def counting(self, count, then):
        """A command that adds one to the run count kept in file `count`,
        then runs the lines `then` (where n is the count before this run)."""
        script = ("import os, sys, time\n"
                  "p = sys.argv[1]\n"
                  "n = int(open(p).read()) if os.path.exists(p) else 0\n"
                  "open(p, 'w').write(str(n + 1))\n") + then
        return [sys.executable, "-c", script, count]

    def test_keeps_the_fastest_run(self):
        with tempfile.TemporaryDirectory() as d:
            count = os.path.join(d, "count")
            # Runs sleep 0.8 s, 0 s, 0.5 s in turn: the second is kept. The
            # gaps are far wider than a Python start on a loaded machine (the
            # test command runs two tests at a time): with 0.3, 0.02 and 0.2 s
            # this was the file's only assertion on time, and the file failed
            # once in a full test run while passing alone.
            cmd = self.counting(count, "time.sleep([0.8, 0, 0.5][n])\nprint('run', n)\n")
            r = run_bench.Bench.timed(self.bench(3), cmd, timeout=30)
            self.assertTrue(r.ok)
            self.assertIn("run 1", r.stdout)
            self.assertLess(r.wall, 0.5)
            self.assertEqual(open(count).read(), "3")

    def test_once_by_default_and_a_failure_ends_it(self):
        with tempfile.TemporaryDirectory() as d:
            count = os.path.join(d, "count")
            cmd = self.counting(count, "sys.exit(3)\n")
            r = run_bench.Bench.timed(self.bench(5), cmd, timeout=30)
            self.assertFalse(r.ok)
            self.assertEqual(open(count).read(), "1")
            os.remove(count)
            run_bench.Bench.timed(self.bench(1), cmd, timeout=30)
            self.assertEqual(open(count).read(), "1")


class ParseStats(unittest.TestCase):
    def test_reads_units_and_names(self):
        stats = run_bench.parse_stats(
            "imaginc: parse: 12.5 ms\nevaluate = 0.25 s\nBVH build: 300 us\nrays: 1200\n"
            "rays/s: 3.5 Mrays/s\nsome other line\n")
        self.assertAlmostEqual(stats["parse"], 0.0125)
        self.assertAlmostEqual(stats["evaluate"], 0.25)
        self.assertAlmostEqual(stats["bvh_build"], 0.0003)
        self.assertEqual(stats["rays"], 1200)
        self.assertAlmostEqual(stats["rays_s"], 3.5e6)
        self.assertEqual(run_bench.run_figures(stats)["bvh_s"], 0.0003)
        self.assertIsNone(run_bench.run_figures(stats)["codegen_s"])

    def test_reads_the_products_report(self):
        # The lines of `imaginc --jit --stats` from the scene cache (runtime/exe/StatsReport.h).
        text = ("imaginc: stats: parse: 5.314 ms\nimaginc: stats: lower: 1.060 ms\n"
                "imaginc: stats: evaluate: 0.348 ms\nimaginc: stats: scene cache load: 1.230 ms\n"
                "imaginc: stats: compiled code: from the scene cache (the back end is not loaded)\n"
                "imaginc: stats: bvh build: 0.167 ms\nimaginc: stats: render: 18.434 ms\n"
                "imaginc: stats: output: 6.875 ms\nimaginc: stats: samples per pixel: 1.465\n"
                "imaginc: stats: rays: 193505\nimaginc: stats: rays per second: 10.5 Mrays/s\n"
                "imaginc: stats: peak memory: 11.6 MB\n")
        fig = run_bench.run_figures(run_bench.parse_stats(text))
        self.assertAlmostEqual(fig["render_s"], 0.018434)
        self.assertAlmostEqual(fig["bvh_s"], 0.000167)
        self.assertEqual(fig["rays"], 193505)
        self.assertAlmostEqual(fig["rays_per_s"], 10.5e6)
        self.assertAlmostEqual(fig["mean_spp"], 1.465)
        self.assertAlmostEqual(fig["compile_s"], (5.314 + 1.060 + 0.348 + 1.230) / 1e3)
        self.assertIsNone(fig["optimise_s"])
        # An executable prints no compile stages.
        self.assertIsNone(run_bench.run_figures(run_bench.parse_stats("imaginc: stats: render: 2 ms\n"))["compile_s"])

    def test_ignores_prose(self):
        self.assertEqual(run_bench.parse_stats("rendering 640x480 at 4 spp\n0.5\n"), {})


class ScalingScene(unittest.TestCase):
    def test_counts_and_frames_the_grid(self):
        text = run_bench.scaling_scene(10)
        self.assertIn("for (i, 0, 9, 1)", text)
        self.assertIn("for (j, 0, 9, 1)", text)
        self.assertIn("camera { [0, -16, 12]", text)


class Suite(unittest.TestCase):
    def test_every_scene_and_counterpart_exists(self):
        for s in run_bench.load_suite(None, "/fonts"):
            self.assertTrue(os.path.exists(s["path"]), s["path"])
            if s.get("povray"):
                self.assertTrue(os.path.exists(os.path.join(run_bench.POVRAY_DIR, s["povray"])), s["povray"])
            for old in (s.get("smoke_substitute") or {}):
                with open(s["path"]) as f:
                    self.assertIn(old, f.read())
        self.assertEqual([s["name"] for s in run_bench.load_suite({"whitted"}, None)], ["whitted"])


class ResultsMarkdown(unittest.TestCase):
    """Regenerating RESULTS.md keeps the sections measured by hand (RESULTS-by-hand.md)."""

    def write(self, hand):
        import types
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "out")
            os.makedirs(out)
            open(os.path.join(out, "bench.csv"), "w").write("scene\n")
            if hand is not None:
                open(os.path.join(d, "RESULTS-by-hand.md"), "w").write(hand)
            args = types.SimpleNamespace(results_md=os.path.join(d, "RESULTS.md"), out=out, size=(4, 3),
                                         ladder=[1], ref_factor=16, threads=2)
            tools = types.SimpleNamespace(version="test")
            run_bench.write_results_md(args, tools, "a machine", ["## Runs", "", "generated"], [], 1.0, ["--x"])
            return open(args.results_md).read().split("\n")

    def test_hand_sections_come_after_the_generated_ones_and_before_the_plots(self):
        md = self.write("## By hand\n\nmeasured\n")
        self.assertLess(md.index("generated"), md.index("## By hand"))
        self.assertLess(md.index("measured"), md.index("## Plots"))
        self.assertEqual(md[md.index("## By hand") - 1], "")

    def test_without_the_file_only_the_generated_sections(self):
        md = self.write(None)
        self.assertEqual(md[md.index("generated") + 1:md.index("## Plots")], [""])


if __name__ == "__main__":
    unittest.main()
