#include "config/doubts.hpp"

namespace swarm {

std::vector<std::string> glbs_doubts(const ScenarioConfig& c)
{
    std::vector<std::string> out;
    // The A-GLBS needs |R_async| distinct robots to confirm the fire (paper, Section 4.1).
    if (c.swarm.robots < c.glbs.r_async())
        out.push_back(std::to_string(c.swarm.robots) + " robots cannot switch: |R_async| = glbs.r_est + " +
                      "glbs.delta_r_sync + glbs.delta_r_async = " + std::to_string(c.glbs.r_async()) +
                      " robots must confirm the fire; the run will end in too_few_robots");
    // Then every robot must find the fire itself: nobody is left to be told of it.
    else if (c.swarm.robots == c.glbs.r_async())
        out.push_back(std::to_string(c.swarm.robots) + " robots are exactly |R_async|: every robot must find the " +
                      "fire itself before the A-GLBS completes (in 7 m^2 at density 1, N = 7, 17 of 30 runs of " +
                      "docs/results/geth did not within 300 s)");
    return out;
}

} // namespace swarm
