#include "node/chain/block_tree.hpp"

#include "node/chain/fork_choice.hpp"

#include <algorithm>
#include <set>

namespace swarm::chain {

std::string_view to_string(TreeError e)
{
    switch (e) {
    case TreeError::bad_state_root: return "bad_state_root";
    case TreeError::bad_genesis: return "bad_genesis";
    }
    return "unknown";
}

std::string to_string(const Rejection& r)
{
    return std::visit([](auto e) { return std::string(to_string(e)); }, r);
}

std::string_view to_string(AddStatus s)
{
    switch (s) {
    case AddStatus::accepted: return "accepted";
    case AddStatus::duplicate: return "duplicate";
    case AddStatus::orphan: return "orphan";
    case AddStatus::future: return "future";
    case AddStatus::invalid: return "invalid";
    }
    return "unknown";
}

BlockTree::BlockTree(const Genesis& genesis, BlockTreeLimits limits) : m_genesis(genesis), m_limits(limits)
{
    ChainState state(genesis.contract);
    Block block = genesis_block(genesis, state.state_root());
    const Hash hash = block_hash(block);
    m_entries.emplace(hash, Entry{std::move(block), 0, 0, std::move(state), {}});
    m_canonical.push_back(hash);
}

bool BlockTree::holds(const Hash& hash) const { return m_orphans.count(hash) != 0 || m_future.count(hash) != 0; }

const Block* BlockTree::find(const Hash& hash) const
{
    const auto it = m_entries.find(hash);
    return it == m_entries.end() ? nullptr : &it->second.block;
}

const ChainState* BlockTree::state_of(const Hash& hash) const
{
    const auto it = m_entries.find(hash);
    return it == m_entries.end() ? nullptr : &it->second.state;
}

const std::vector<Receipt>* BlockTree::receipts_of(const Hash& hash) const
{
    const auto it = m_entries.find(hash);
    return it == m_entries.end() ? nullptr : &it->second.receipts;
}

std::optional<std::uint64_t> BlockTree::total_difficulty_of(const Hash& hash) const
{
    const auto it = m_entries.find(hash);
    if (it == m_entries.end())
        return std::nullopt;
    return it->second.total_difficulty;
}

std::optional<Hash> BlockTree::canonical(BlockNumber number) const
{
    if (number >= m_canonical.size())
        return std::nullopt;
    return m_canonical[number];
}

std::vector<Address> BlockTree::recent_sealers(const Hash& hash) const
{
    std::vector<Address> out;
    const std::size_t want = signer_limit(m_genesis.sealers.size()) - 1;
    const Entry* e = &entry(hash);
    while (out.size() < want && e->number > 0) {
        out.push_back(e->block.header.sealer);
        e = &entry(e->block.header.parent);
    }
    return out;
}

AddResult BlockTree::add(const Hash& hash, const Block& block, TimestampMs now, BlockSource from)
{
    if (contains(hash) || holds(hash))
        return {AddStatus::duplicate, std::nullopt, std::nullopt};
    // Our genesis is built, never received: any other block 0 follows other rules.
    if (block.header.number == 0)
        return {AddStatus::invalid, Rejection{TreeError::bad_genesis}, std::nullopt};
    // Context-free checks first, so that only sealed blocks of known sealers are ever held.
    if (auto e = check(block, m_genesis))
        return {AddStatus::invalid, Rejection{*e}, std::nullopt};
    if (block.header.timestamp > now + future_tolerance_ms) {
        hold(m_future, m_limits.max_future, hash, block, from);
        return {AddStatus::future, std::nullopt, std::nullopt};
    }
    if (!contains(block.header.parent)) {
        hold(m_orphans, m_limits.max_orphans, hash, block, from);
        return {AddStatus::orphan, std::nullopt, std::nullopt};
    }
    const Hash old_head = head_hash();
    if (auto r = connect(hash, block))
        return {AddStatus::invalid, r, std::nullopt};
    connect_orphans_of(hash);
    AddResult result{AddStatus::accepted, std::nullopt, std::nullopt};
    if (head_hash() != old_head)
        result.head_change = change_between(old_head, head_hash());
    return result;
}

std::vector<Released> BlockTree::on_time(TimestampMs now)
{
    std::vector<std::pair<TimestampMs, Hash>> due;
    for (const auto& [hash, held] : m_future)
        if (held.block.header.timestamp <= now + future_tolerance_ms)
            due.emplace_back(held.block.header.timestamp, hash);
    std::sort(due.begin(), due.end());
    std::vector<Released> released;
    for (const auto& [stamp, hash] : due) {
        Held held = std::move(m_future.at(hash));
        m_future.erase(hash);
        Released r{hash, std::move(held.block), held.from, {}};
        r.result = add(hash, r.block, now, held.from); // held by its hash: no need to hash it again
        released.push_back(std::move(r));
    }
    return released;
}

std::optional<Rejection> BlockTree::connect(const Hash& hash, const Block& block)
{
    const Entry& parent = entry(block.header.parent);
    if (auto e = validate_clique(m_genesis, block.header, parent.block.header, recent_sealers(block.header.parent)))
        return Rejection{*e};
    ChainState state = parent.state;
    auto receipts = state.apply_block(block.transactions, block.header.timestamp, block.header.number);
    if (!receipts)
        return Rejection{receipts.error().error};
    if (state.state_root() != block.header.state_root)
        return Rejection{TreeError::bad_state_root};
    m_entries.emplace(hash, Entry{block, parent.number + 1, parent.total_difficulty + block.header.difficulty,
                                  std::move(state), std::move(receipts).value()});
    m_accepted.push_back(hash);
    if (better_than_head(hash))
        set_head(hash);
    return std::nullopt;
}

void BlockTree::connect_orphans_of(const Hash& parent)
{
    std::vector<Hash> connected{parent};
    while (!connected.empty()) {
        const Hash p = connected.back();
        connected.pop_back();
        std::vector<Hash> children;
        for (const auto& [hash, held] : m_orphans)
            if (held.block.header.parent == p)
                children.push_back(hash);
        for (const auto& child : children) {
            Block block = std::move(m_orphans.at(child).block);
            m_orphans.erase(child);
            // An invalid orphan is dropped like any invalid block.
            if (!connect(child, block))
                connected.push_back(child);
        }
    }
}

void BlockTree::hold(std::map<Hash, Held>& pool, std::size_t limit, const Hash& hash, const Block& block,
                     BlockSource from)
{
    if (limit == 0)
        return;
    if (pool.size() >= limit) {
        auto oldest = std::min_element(
            pool.begin(), pool.end(), [](const auto& a, const auto& b) { return a.second.arrival < b.second.arrival; });
        pool.erase(oldest);
    }
    pool.emplace(hash, Held{block, from, m_arrivals++});
}

bool BlockTree::better_than_head(const Hash& hash) const
{
    const Entry& e = entry(hash);
    const Hash& head = head_hash();
    const Entry& h = entry(head);
    return better_head(HeadRank<Hash>{e.total_difficulty, e.number, hash},
                       HeadRank<Hash>{h.total_difficulty, h.number, head});
}

void BlockTree::set_head(const Hash& hash)
{
    std::vector<Hash> branch;
    Hash h = hash;
    while (true) {
        const Entry& e = entry(h);
        if (e.number < m_canonical.size() && m_canonical[e.number] == h)
            break;
        branch.push_back(h);
        h = e.block.header.parent;
    }
    m_canonical.resize(entry(h).number + 1);
    m_canonical.insert(m_canonical.end(), branch.rbegin(), branch.rend());
}

HeadChange BlockTree::change_between(const Hash& old_head, const Hash& new_head) const
{
    HeadChange change;
    change.old_head = old_head;
    change.new_head = new_head;
    change.old_height = entry(old_head).number;
    change.new_height = entry(new_head).number;

    std::vector<Hash> old_branch, new_branch; // newest first
    Hash a = old_head, b = new_head;
    while (a != b) {
        if (entry(a).number >= entry(b).number) {
            old_branch.push_back(a);
            a = entry(a).block.header.parent;
        } else {
            new_branch.push_back(b);
            b = entry(b).block.header.parent;
        }
    }
    change.common_ancestor = a;
    change.added.assign(new_branch.rbegin(), new_branch.rend());

    std::set<Hash> kept;
    for (const auto& h : new_branch)
        for (const auto& tx : entry(h).block.transactions)
            kept.insert(tx_hash(tx));
    for (auto it = old_branch.rbegin(); it != old_branch.rend(); ++it)
        for (const auto& tx : entry(*it).block.transactions)
            if (!kept.count(tx_hash(tx)))
                change.abandoned.push_back(tx);
    return change;
}

} // namespace swarm::chain
