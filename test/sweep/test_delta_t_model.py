"""The model of Δt_q from the network (launch/sweep/delta_t_model.py): its features, its fit and
its goal. Pure: no swarm-sim. Run by CTest (label sweep) as
/usr/bin/python3 -m unittest discover -s test/sweep."""
import os
import sys
import unittest

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "launch", "sweep"))
import delta_t_model  # noqa: E402


def config(latency=0.25, jitter=0.5, setup_delay=1.0, loss=0.0, bandwidth=0.0):
    return {"comm.latency": latency, "comm.jitter": jitter, "comm.setup_delay": setup_delay, "comm.loss": loss,
            "comm.bandwidth": bandwidth}


class Model(unittest.TestCase):
    def test_the_features_are_what_a_hop_costs(self):
        self.assertEqual(delta_t_model.features(config()), [1.0, 0.5, 0.5, 1.0, 0.0, 0.0])
        x = delta_t_model.features(config(loss=0.2, bandwidth=2000.0))
        self.assertAlmostEqual(x[4], 0.25)
        self.assertAlmostEqual(x[5], 0.5, msg="a 1 kB block on a 2 kB/s link")

    def test_a_linear_truth_is_recovered_and_predicts_points_it_did_not_see(self):
        truth = np.array([3.0, 8.0, 2.0, 1.5, 4.0, 2.0])
        one_factor = [config(), config(latency=1.0), config(jitter=2.0), config(setup_delay=4.0), config(loss=0.3),
                      config(bandwidth=2000.0), config(latency=0.0)]
        x = np.array([delta_t_model.features(c) for c in one_factor])
        w = delta_t_model.fit(x, x @ truth)
        np.testing.assert_allclose(w, truth, atol=1e-9)
        unseen = delta_t_model.features(config(latency=1.0, jitter=1.0, loss=0.2))
        self.assertAlmostEqual(float(np.dot(w, unseen)), float(np.dot(truth, unseen)))

    def test_the_goal_is_a_fifth_or_a_second_whichever_is_larger(self):
        self.assertTrue(delta_t_model.within_goal(11.9, 10.0))
        self.assertFalse(delta_t_model.within_goal(12.1, 10.0))
        self.assertTrue(delta_t_model.within_goal(3.9, 3.0), "1 s around a short Δt")
        self.assertFalse(delta_t_model.within_goal(1.9, 3.0))


if __name__ == "__main__":
    unittest.main()
