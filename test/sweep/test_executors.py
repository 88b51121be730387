"""How the Slurm executor splits a sweep's job list into array tasks (launch/sweep/executors.py), and
which lines a worker runs (launch/sweep/worker.py). Pure: no Slurm, no swarm-sim."""
import os
import sys
import unittest
from unittest import mock

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "launch", "sweep"))
import executors  # noqa: E402
import worker  # noqa: E402


def slurm(slots: int, task_runs=None) -> executors.Slurm:
    s = executors.Slurm(task_runs, 1, None, None, None)
    s.slots = lambda: slots
    return s


class SlurmTasks(unittest.TestCase):
    def test_every_job_is_dealt_to_exactly_one_task_and_every_worker_runs_its_own(self):
        for count, tasks in ((1, 1), (4, 2), (10, 3), (540, 8), (2161, 1000)):
            runs = []
            for task in range(tasks):
                with mock.patch.dict(os.environ, {"SLURM_ARRAY_TASK_ID": str(task)}):
                    mine = worker.indexes(["--slurm-tasks", str(tasks)], count)
                self.assertEqual(mine, sorted(mine), "longest first within a task")
                runs += mine
            self.assertEqual(sorted(runs), list(range(count)), (count, tasks))

    def test_a_snake_draft_gives_every_task_the_same_mix_of_long_and_short_runs(self):
        costs = sorted(range(1, 41), reverse=True)  # longest first, as the sweep orders them
        sums = [0] * 4
        for i, c in enumerate(costs):
            sums[executors.snake_task(i, 4)] += c
        self.assertEqual(max(sums) - min(sums), 0, sums)  # dealt round-robin, task 0 would get 30 more

    def test_a_task_per_cpu_and_more_waves_only_for_a_large_sweep(self):
        self.assertEqual(slurm(2).task_count(4), 2)        # a tiny sweep: both CPUs
        self.assertEqual(slurm(2).task_count(1), 1)
        self.assertEqual(slurm(2).task_count(60), 2)       # 30 runs a task: one wave
        self.assertEqual(slurm(2).task_count(540), 8)      # the paper's matrix: 4 waves of 2
        self.assertEqual(slurm(500).task_count(540), 500)  # a big cluster: every CPU
        self.assertEqual(slurm(5000).task_count(5000), executors.SLURM_MAX_TASKS)

    def test_task_runs_sets_the_runs_per_task(self):
        self.assertEqual(slurm(2, task_runs=1).task_count(10), 10)
        self.assertEqual(slurm(2, task_runs=3).task_count(10), 4)
        self.assertEqual(slurm(2, task_runs=1).task_count(5000), executors.SLURM_MAX_TASKS)


if __name__ == "__main__":
    unittest.main()
