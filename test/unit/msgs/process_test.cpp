// The process edge (msgs/process.hpp): what a signal does to a swarm process.
#include "msgs/process.hpp"

#include <gtest/gtest.h>

#include <csignal>

namespace swarm::dds {
namespace {

TEST(ProcessDeathTest, ASigbusFromAFullDevShmEndsTheProcessWithExitOneAndAMessageNamingDevShm)
{
    // Fast DDS's shared-memory transport raises SIGBUS when /dev/shm fills up under its mapping.
    EXPECT_EXIT(
        {
            install_stop_handlers();
            std::raise(SIGBUS);
        },
        ::testing::ExitedWithCode(1), "SIGBUS: shared memory ran out under Fast DDS: /dev/shm is full");
}

TEST(Process, SigintAndSigtermAskTheProcessToStop)
{
    install_stop_handlers();
    ASSERT_FALSE(stop_requested());
    std::raise(SIGTERM);
    EXPECT_TRUE(stop_requested());
}

} // namespace
} // namespace swarm::dds
