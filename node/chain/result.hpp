#pragma once
// A value or a typed reason (std::expected is C++23). Consensus code returns these instead of
// throwing: an invalid peer message is a value, not an exception. Discarding one would drop
// the reason unseen, so the compiler refuses it.
#include <utility>
#include <variant>

namespace swarm::chain {

template <class T, class E> class [[nodiscard]] Result {
public:
    Result(T value) : m_v(std::in_place_index<0>, std::move(value)) {}
    Result(E error) : m_v(std::in_place_index<1>, error) {}

    bool ok() const { return m_v.index() == 0; }
    explicit operator bool() const { return ok(); }
    const T& value() const& { return std::get<0>(m_v); }
    T& value() & { return std::get<0>(m_v); }
    T&& value() && { return std::get<0>(std::move(m_v)); }
    const T& operator*() const& { return value(); }
    const T* operator->() const { return &value(); }
    E error() const { return std::get<1>(m_v); }

private:
    std::variant<T, E> m_v;
};

} // namespace swarm::chain
