#pragma once
// The default fixture of the contract tests: default ContractParams (R_est 4, ΔR_sync 2,
// ΔR_async 1, so |R_sync| = 6 and |R_async| = 7; Δt 10 s; same-fire radius 600 mm) and a set
// of constant robot addresses. Tests change only what differs.
#include "node/chain/chain_state.hpp"
#include "node/chain/contract.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace swarm::chain::test {

/// Robot i's constant address: recognisable in failure output (i in the first and last byte).
inline Address robot(std::uint8_t i)
{
    Address a{};
    a.front() = i;
    a.back() = i;
    return a;
}

/// robot(first), robot(first + 1), ..., n of them.
inline std::vector<Address> robots(std::uint8_t first, std::uint8_t n)
{
    std::vector<Address> out;
    for (std::uint8_t i = 0; i < n; ++i)
        out.push_back(robot(static_cast<std::uint8_t>(first + i)));
    return out;
}

inline constexpr Location fire_location{1'000, -2'000};
inline constexpr Location far_location{5'000, 3'000};

/// Block n at n × 2 s, the default block period.
inline BlockStamp block_at(BlockNumber n) { return BlockStamp{n, n * 2'000}; }

class ContractFixture : public ::testing::Test {
protected:
    using Outcome = Result<std::vector<Event>, CallError>;

    Outcome report(const Address& from, Location where = fire_location)
    {
        return contract.apply(from, ReportFire{where}, block);
    }
    Outcome confirm(const Address& from, FireId fire = 0) { return contract.apply(from, ConfirmFire{fire}, block); }
    Outcome arrive(const Address& from, FireId fire = 0) { return contract.apply(from, ConfirmArrival{fire}, block); }

    /// Each call must succeed (asserted by the caller through the returned flag).
    bool confirm_all(const std::vector<Address>& who, FireId fire = 0)
    {
        for (const auto& a : who)
            if (!confirm(a, fire))
                return false;
        return true;
    }
    bool arrive_all(const std::vector<Address>& who, FireId fire = 0)
    {
        for (const auto& a : who)
            if (!arrive(a, fire))
                return false;
        return true;
    }

    /// Fire 0 reported by robot(1) and confirmed by robot(2..7): switched, R_async = robot(1..7).
    void switch_fire()
    {
        ASSERT_TRUE(report(robot(1)));
        ASSERT_TRUE(confirm_all(robots(2, 6)));
        ASSERT_TRUE(contract.async_switched(0));
    }

    ContractParams params;
    GlbsContract contract{params};
    BlockStamp block = block_at(1); ///< the block the next call is applied in
};

} // namespace swarm::chain::test
