"""The network axes of an experiment (config/experiments/README.md, "Network axes") and the Δt_q
estimates and intervals of launch/sweep/delta_t.py. Pure: no swarm-sim. Run by CTest (label sweep) as
/usr/bin/python3 -m unittest discover -s test/sweep."""
import math
import os
import sys
import tempfile
import textwrap
import unittest

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "launch", "sweep"))
import delta_t  # noqa: E402
import experiment  # noqa: E402
from experiment import ExperimentError  # noqa: E402

DELAYS = [2.0, 3.0, 4.0, 5.0]


def experiment_file(d: str, body: str) -> str:
    """d/e.yaml: an experiment on the shipped default config with `body` (YAML) after its base."""
    path = os.path.join(d, "e.yaml")
    with open(path, "w") as f:
        f.write(f"base: {os.path.join(os.path.dirname(__file__), '..', '..', 'config', 'default.yaml')}\n")
        f.write(textwrap.dedent(body))
    return path


def ok(*rows, times=1):
    return np.array([[c == "1" for c in r] for r in rows] * times, dtype=bool)


class Designs(unittest.TestCase):
    def test_lists_are_crossed_within_a_design_and_designs_joined_without_repeats(self):
        points = experiment.networks("n", [{}, {"comm.latency": [0.5, 1.0]},
                                           {"comm.latency": [0.5, 2.0], "comm.loss": [0, 0.1]}])
        self.assertEqual([p.label for p in points],
                         ["base", "latency_0.5", "latency_1.0",
                          "latency_0.5-loss_0", "latency_0.5-loss_0.1", "latency_2.0-loss_0", "latency_2.0-loss_0.1"])
        self.assertEqual(points[4].overrides, (("comm.latency", "0.5"), ("comm.loss", "0.1")))
        self.assertEqual(experiment.networks("n", [{}, {}]), [experiment.Network("base", ())])

    def test_a_bad_design_is_refused_naming_it(self):
        for designs, needle in (([{"seed": [1, 2]}], "n[0]: seed: is the sweep's own"),
                                ([{"comm.latency": []}], "n[0]: comm.latency: an empty list"),
                                ([{}, {"comm.loss": [0.1, 0.1]}], "n[1]: comm.loss: repeated value"),
                                ([{}, "comm.loss"], "n[1]: expected a mapping"),
                                ([{"comm": {"loss": [0.1]}}], "n[0]: comm: cannot pass"),
                                ([], "n: expected a non-empty list")):
            with self.assertRaises(ExperimentError) as e:
                experiment.networks("n", designs)
            self.assertIn(needle, str(e.exception))

    def test_a_point_s_overrides_come_last_and_it_has_no_axes_of_its_own(self):
        with tempfile.TemporaryDirectory() as d:
            path = experiment_file(d, """\
                arenas: [7]
                densities: [2]
                repetitions: 1
                delays: {from: 2, to: 3, step: 1}
                duration: 100
                set: {comm.latency: 0.1}
                networks: [{comm.latency: 0.7}]
                """)
            spec = experiment.load(path, cli_overrides=[("comm.jitter", "0")])
            point = spec.at(spec.networks[0])
            self.assertEqual(point.overrides, [("comm.latency", "0.1"), ("comm.jitter", "0"), ("comm.latency", "0.7")])
            self.assertEqual(point.networks, [])
            self.assertEqual(point.identity()["seed"], spec.identity()["seed"])
            self.assertNotIn("networks", spec.identity())  # the points may grow like the grid
            self.assertEqual(spec.to_json()["networks"], [{"label": "latency_0.7", "overrides": [["comm.latency", "0.7"]]}])

    def test_an_auto_point_runs_long_enough_for_its_largest_bound(self):
        import plan
        with tempfile.TemporaryDirectory() as d:
            path = experiment_file(d, """\
                arenas: [7, 14]
                densities: [2]
                repetitions: 1
                delays: {from: 2, to: 30, step: 1}
                duration: {7: 300, 14: 600}
                networks: [{}, {glbs.imposed_delay: auto}, {glbs.imposed_delay: auto, glbs.delay_bounds: "[2.0, 20.0]"}]
                """)
            spec = experiment.load(path)
            durations = [[r.duration for r in plan.plan(spec.at(n))] for n in spec.networks]
            # The default bounds reach 120 s, 90 s past the largest Δt replayed; bounds inside it add nothing.
            self.assertEqual(durations, [[300.0, 600.0], [390.0, 690.0], [300.0, 600.0]])


class Threshold(unittest.TestCase):
    def test_the_smallest_delay_from_which_every_larger_one_reaches_the_share(self):
        runs = ok("0111", "0011", "1111", "0001", times=10)  # shares 0.25, 0.5, 0.75, 1
        self.assertEqual(delta_t.threshold(runs, DELAYS, 0.95), 5.0)
        self.assertEqual(delta_t.threshold(runs, DELAYS, 0.75), 4.0)
        self.assertEqual(delta_t.threshold(runs, DELAYS, 0.25), 2.0)

    def test_a_failure_at_a_larger_delay_moves_it_past_that_delay(self):
        # Fine at 2 s, then a dip at 3 s: Δt_95 is 4, not 2 (the paper's non-monotone runs).
        self.assertEqual(delta_t.threshold(ok("1011", times=20), DELAYS, 0.95), 4.0)
        # Short of the share at the largest delay: no Δt of the grid is enough.
        self.assertIsNone(delta_t.threshold(ok("1110", "1111"), DELAYS, 0.95))
        self.assertIsNone(delta_t.threshold(np.zeros((0, 4), dtype=bool), DELAYS, 0.95))

    def test_the_interval_holds_the_estimate(self):
        runs = ok("0111", "0011", "1111", "0001", "0111", times=6)
        for q in (0.5, 0.8, 0.95):
            lo, hi = delta_t.interval(runs, DELAYS, q)
            self.assertLessEqual(lo, delta_t.threshold(runs, DELAYS, q))
            self.assertGreaterEqual(hi, delta_t.threshold(runs, DELAYS, q))

    def test_no_failure_shows_a_share_only_with_enough_runs(self):
        # Wilson's lower bound of n successes in n runs is n / (n + z²): 99 % needs 381 runs.
        self.assertEqual(delta_t.interval(ok("0011", times=381), DELAYS, 0.99), (4.0, 4.0))
        lo, hi = delta_t.interval(ok("0011", times=380), DELAYS, 0.99)
        self.assertEqual(lo, 4.0)
        self.assertTrue(math.isinf(hi))
        self.assertEqual(delta_t.interval(ok("0011", times=73), DELAYS, 0.95), (4.0, 4.0))

    def test_one_run_in_fifty_that_fails_late_makes_the_upper_end_open(self):
        runs = np.vstack([ok("1111", times=50), ok("1110")])
        self.assertEqual(delta_t.threshold(runs, DELAYS, 0.95), 2.0)
        lo, hi = delta_t.interval(runs, DELAYS, 0.99)
        self.assertEqual(lo, 2.0)
        self.assertTrue(math.isinf(hi))
        self.assertFalse(delta_t.narrow_enough(delta_t.threshold(runs, DELAYS, 0.99), (lo, hi)))

    def test_the_wilson_interval_is_the_textbook_one(self):
        low, high = delta_t.wilson(np.array([8.0]), 10)  # 8 of 10: 0.490-0.943 (Wilson 1927)
        self.assertAlmostEqual(low[0], 0.4902, places=3)
        self.assertAlmostEqual(high[0], 0.9433, places=3)

    def test_narrow_enough_is_within_a_fifth_or_a_second(self):
        self.assertTrue(delta_t.narrow_enough(10.0, (8.0, 12.0)))
        self.assertFalse(delta_t.narrow_enough(10.0, (8.0, 12.5)))
        self.assertTrue(delta_t.narrow_enough(2.0, (1.0, 3.0)))   # the 1 s floor
        self.assertFalse(delta_t.narrow_enough(None, None))



class GrowingTheGrid(unittest.TestCase):
    """A resumed sweep may add an arena: the duration table holds only the grid's arenas."""

    def spec(self, d, arenas, durations):
        path = experiment_file(d, f"""\
            arenas: [7, 14]
            densities: [2]
            repetitions: 1
            delays: {{from: 2, to: 3, step: 1}}
            duration: {durations}
            """)
        return experiment.load(path, arenas=arenas)

    def test_an_arena_added_or_left_out_keeps_the_others_durations(self):
        import sweep
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "out")
            sweep.check_spec(out, self.spec(d, [7.0], "{7: 100, 14: 200}"))
            sweep.check_spec(out, self.spec(d, [7.0, 14.0], "{7: 100, 14: 200}"))
            sweep.check_spec(out, self.spec(d, [7.0], "{7: 100, 14: 200}"))
            # 14 m² ran at 200 s: it stays in the spec although this invocation left it out.
            with self.assertRaises(sweep.UsageError) as e:
                sweep.check_spec(out, self.spec(d, [14.0], "{7: 100, 14: 250}"))
            self.assertIn("duration", str(e.exception))
            with self.assertRaises(sweep.UsageError):
                sweep.check_spec(out, self.spec(d, [7.0], "{7: 120, 14: 200}"))

if __name__ == "__main__":
    unittest.main()
