#!/usr/bin/env python3
"""Unit tests of run_bench.py's own logic (the CTest test bench_logic):
reading a compiler breakdown, the time to reach an error, and the race's
sampling modes (each renderer's uniform and adaptive ladders, the best of them)."""
import os
import sys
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
        self.assertEqual(run_bench.stat_lookup(stats, "bvh", "build"), 0.0003)
        self.assertIsNone(run_bench.stat_lookup(stats, "codegen"))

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


if __name__ == "__main__":
    unittest.main()
