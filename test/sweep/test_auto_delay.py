"""A swarm that chooses its own Δt in a sweep (glbs.imposed_delay: auto, issue 27): how the sweep
runs such a point and launch/sweep/auto_delay.py's comparison with its fixed twin. Pure: no
swarm-sim. Run by CTest (label sweep) as /usr/bin/python3 -m unittest discover -s test/sweep."""
import json
import os
import sys
import tempfile
import textwrap
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "launch", "sweep"))
import auto_delay  # noqa: E402
import experiment  # noqa: E402
import plan  # noqa: E402
import sweep  # noqa: E402

DEFAULT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "config", "default.yaml")


def spec_of(text: str, d: str):
    path = os.path.join(d, "e.yaml")
    with open(path, "w") as f:
        f.write(textwrap.dedent(f"""\
            base: {DEFAULT}
            arenas: [7]
            densities: [2]
            repetitions: 1
            delays: {{from: 2, to: 30, step: 1}}
            duration: 100
            stop_after_ready: {{margin: 10}}
            """) + textwrap.dedent(text))
    return experiment.load(path)


class Running(unittest.TestCase):
    def test_an_auto_point_runs_as_it_is_and_stops_after_its_largest_delay(self):
        with tempfile.TemporaryDirectory() as d:
            spec = spec_of("""\
                set: {glbs.delay_bounds: "[3.0, 45.0]"}
                networks: [{}, {glbs.imposed_delay: auto}]
                """, d)
            fixed, auto = (spec.at(n) for n in spec.networks)
            self.assertEqual([n.auto_delay() for n in spec.networks], [False, True])
            self.assertIsNone(experiment.auto_delay_max(fixed))
            self.assertEqual(experiment.auto_delay_max(auto), 45.0)
            run = plan.plan(auto)[0]
            cmd = sweep.Runner(auto, d, "/nowhere", False).sim_command(run, os.path.join(d, "r"))
            self.assertNotIn("glbs.imposed_delay=30", cmd, "the replay's largest Δt would undo auto")
            self.assertEqual(cmd[cmd.index("--stop-after-ready") + 1], "55")
            cmd = sweep.Runner(fixed, d, "/nowhere", False).sim_command(run, os.path.join(d, "r"))
            self.assertIn("glbs.imposed_delay=30", cmd)
            self.assertEqual(cmd[cmd.index("--stop-after-ready") + 1], "40")

    def test_the_base_config_s_bounds_apply_when_no_override_sets_them(self):
        with tempfile.TemporaryDirectory() as d:
            spec = spec_of("set: {glbs.imposed_delay: auto}\n", d)
            self.assertEqual(experiment.auto_delay_max(spec), 120.0)

    def test_an_auto_run_is_finished_without_a_delay_to_replay(self):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "result.json")
            result = {k: None for k in plan.RESULT_KEYS}
            result.update({"trigger": "paper", "auto_delay": True, "by_delay": []})
            with open(path, "w") as f:
                json.dump(result, f)
            self.assertIsNotNone(plan.load_result(path, 29))
            result.pop("auto_delay")
            with open(path, "w") as f:
                json.dump(result, f)
            self.assertIsNone(plan.load_result(path, 29), "a fixed run without its replay is not finished")


def fixed_row(fail_at=()):
    """A twin's run at Δt 1..4 s that put the fire out at every Δt but those of fail_at."""
    return {"t_a3": 1.0, "by_delay": [{"ground_truth": d not in fail_at, "s_glbs_time": 0.5 + d} for d in (1, 2, 3, 4)]}


def auto_row(chosen, out=True):
    return {"t_a3": 1.0, "ground_truth": out, "imposed_delay": chosen, "s_glbs_time": chosen + 0.5}


class Comparing(unittest.TestCase):
    def setUp(self):
        self.spec = experiment.Spec(name="x", experiment_path="", base=DEFAULT, base_sha256="", seed=1, arenas=[7],
                                    densities=[2], repetitions=1, delays=(1.0, 4.0, 1.0), duration={},
                                    stop_after_ready=None, stop_margin=None)

    def point(self, overrides, rows):
        return (experiment.Network(experiment.network_label(overrides), tuple(overrides)), self.spec, rows)

    def test_each_auto_point_meets_the_twin_with_its_overrides_but_the_delay(self):
        points = [self.point([], []), self.point([("comm.loss", "0.1")], []),
                  self.point([("comm.loss", "0.1"), ("glbs.imposed_delay", "auto")], []),
                  self.point([("glbs.imposed_delay", "auto")], []),
                  self.point([("comm.jitter", "1"), ("glbs.imposed_delay", "auto")], [])]
        found = [(a[0].label, t[0].label if t else None) for a, t in auto_delay.pairs(points)]
        self.assertEqual(found, [("loss_0.1-imposed_delay_auto", "loss_0.1"), ("imposed_delay_auto", "base"),
                                 ("jitter_1-imposed_delay_auto", None)])

    def test_the_goals_are_judged_from_the_runs(self):
        # The twin: 100 runs, two fail at 2 s: Δt_99 is 3 s, S-GLBS 3.5 s there.
        twin = self.point([], [fixed_row(fail_at=(2,))] * 2 + [fixed_row(fail_at=(1,))] * 98)
        fast = self.point([("glbs.imposed_delay", "auto")], [auto_row(4.0)] * 100 + [{"t_a3": None}])
        row = auto_delay.compare(fast, twin)
        self.assertEqual((row["fixed_dt99"], row["fixed_success"], row["fixed_s_glbs_median"]), (3.0, 1.0, 3.5))
        self.assertEqual((row["auto_runs"], row["auto_success"], row["chosen_median"]), (100, 1.0, 4.0))
        self.assertTrue(row["success_goal"])
        self.assertTrue(row["time_goal"], "4.5 s is within 1.5 x 3.5 s")
        slow = self.point([("glbs.imposed_delay", "auto")], [auto_row(9.0)] * 98 + [auto_row(2.0, out=False)] * 2)
        row = auto_delay.compare(slow, twin)
        self.assertEqual(row["auto_success"], 0.98)
        self.assertFalse(row["success_goal"])
        self.assertFalse(row["time_goal"], "9.5 s is more than 1.5 x 3.5 s")
        self.assertEqual((row["chosen_min"], row["chosen_max"]), (2.0, 9.0))

    def test_the_tables_are_written_only_for_a_sweep_with_auto_points(self):
        with tempfile.TemporaryDirectory() as d:
            j = {"name": "x", "delays": [1.0, 4.0, 1.0]}
            twin = self.point([], [fixed_row()] * 3)
            self.assertEqual(auto_delay.write(d, j, [twin]), [])
            self.assertFalse(os.path.exists(os.path.join(d, "auto-delay.md")))
            auto_delay.write(d, j, [twin, self.point([("glbs.imposed_delay", "auto")], [auto_row(2.0)] * 3)])
            with open(os.path.join(d, "auto-delay.md")) as f:
                table = f.read()
            self.assertIn("| base | 3 / 3 | 100.0 % |", table)
            with open(os.path.join(d, "auto-delay.csv")) as f:
                self.assertEqual(f.readline().strip().split(","), list(auto_delay.COLUMNS))


if __name__ == "__main__":
    unittest.main()
