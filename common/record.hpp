#pragma once
// Typed records of a run's JSON-lines files (event logs, fire log), written and read through one
// description each, so that the writer and the reader cannot drift apart and the reader's type
// checks are not written by hand. A record is a struct with
//
//   static constexpr const char* where = "the final line";   // names it in errors
//   template <class Self, class Io> static void fields(Self& self, Io& io)
//   {
//       io.required("height", self.height);   // always written; missing: an error
//       io.optional("t_ms", self.t_ms);       // a std::optional, written when set
//       io.listed("sealed", self.sealed);     // a container, written when not empty
//   }
//
// encode() writes the fields in that order (the files' bytes), decode() reads and type-checks
// them (RecordError "\"key\" must be a block hash (64 lowercase hex digits)", "the final line has
// no \"td\""), and describe() lists them for the exported schema. Unknown keys are ignored, so
// that an older reader takes a newer line.
#include "common/json.hpp"

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace swarm::record {

/// A line whose value does not fit its record; what() is the reason, without the file and line.
class RecordError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// 64 lowercase hex digits: a block hash, or a ready state's digest.
struct HashHex {
    std::string text;
    friend bool operator==(const HashHex&, const HashHex&) = default;
};
/// 40 lowercase hex digits: a robot's address.
struct AddressHex {
    std::string text;
    friend bool operator==(const AddressHex&, const AddressHex&) = default;
};
/// A place in the common frame: [x_mm, y_mm].
struct PlaceMm {
    std::int64_t x_mm = 0;
    std::int64_t y_mm = 0;
    friend bool operator==(const PlaceMm&, const PlaceMm&) = default;
};
/// A value or null, always written.
template <class T> struct OrNull {
    std::optional<T> value;
    friend bool operator==(const OrNull&, const OrNull&) = default;
};
/// A robot's id in a list of robots.
struct RobotNumber {
    std::uint32_t id = 0;
    friend bool operator==(const RobotNumber&, const RobotNumber&) = default;
};
/// {name: count, ...}, in the order written.
struct Counts {
    std::vector<std::pair<std::string, std::uint64_t>> items;
    bool empty() const { return items.empty(); }
    /// The count of `name`, 0 when it is not there.
    std::uint64_t of(std::string_view name) const
    {
        for (const auto& [n, count] : items)
            if (n == name)
                return count;
        return 0;
    }
    bool has(std::string_view name) const
    {
        for (const auto& item : items)
            if (item.first == name)
                return true;
        return false;
    }
    friend bool operator==(const Counts&, const Counts&) = default;
};

template <class T>
concept Record = requires
{
    T::where;
};

namespace detail {

inline std::string quoted(std::string_view key) { return "\"" + std::string(key) + "\""; }

inline bool is_hex(std::string_view s, std::size_t length)
{
    if (s.size() != length)
        return false;
    for (const char c : s)
        if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f')))
            return false;
    return true;
}

template <class T> struct Kind;
template <> struct Kind<std::uint64_t> {
    static constexpr const char* one = "a non-negative integer";
    static constexpr const char* many = "non-negative integers";
};
template <> struct Kind<std::int64_t> {
    static constexpr const char* one = "an integer";
    static constexpr const char* many = "integers";
};
template <> struct Kind<bool> {
    static constexpr const char* one = "a boolean";
    static constexpr const char* many = "booleans";
};
template <> struct Kind<std::string> {
    static constexpr const char* one = "a string";
    static constexpr const char* many = "strings";
};
template <> struct Kind<HashHex> {
    static constexpr const char* one = "a block hash (64 lowercase hex digits)";
    static constexpr const char* many = "block hashes (64 lowercase hex digits)";
};
template <> struct Kind<AddressHex> {
    static constexpr const char* one = "an address (40 lowercase hex digits)";
    static constexpr const char* many = "addresses (40 lowercase hex digits)";
};
template <> struct Kind<PlaceMm> {
    static constexpr const char* one = "[x_mm, y_mm], two integers";
    static constexpr const char* many = "places [x_mm, y_mm]";
};
template <> struct Kind<RobotNumber> {
    static constexpr const char* one = "a robot id";
    static constexpr const char* many = "robot ids";
};
template <> struct Kind<Counts> {
    static constexpr const char* one = "an object";
    static constexpr const char* many = "objects";
};

template <class T> std::string one()
{
    if constexpr (Record<T>)
        return "an object";
    else
        return Kind<T>::one;
}
template <class T> std::string many()
{
    if constexpr (Record<T>)
        return "objects";
    else
        return Kind<T>::many;
}

} // namespace detail

// ---- one value ----------------------------------------------------------------------------------

template <Record R> void put(JsonWriter& w, const R& r);

inline void put(JsonWriter& w, std::uint64_t v) { w.value(v); }
inline void put(JsonWriter& w, std::int64_t v) { w.value(v); }
inline void put(JsonWriter& w, bool v) { w.value(v); }
inline void put(JsonWriter& w, const std::string& v) { w.value(v); }
inline void put(JsonWriter& w, const HashHex& v) { w.value(v.text); }
inline void put(JsonWriter& w, const AddressHex& v) { w.value(v.text); }
inline void put(JsonWriter& w, const RobotNumber& v) { w.value(static_cast<std::uint64_t>(v.id)); }
inline void put(JsonWriter& w, const PlaceMm& v) { w.begin_array().value(v.x_mm).value(v.y_mm).end_array(); }
inline void put(JsonWriter& w, const Counts& v)
{
    w.begin_object();
    for (const auto& [name, count] : v.items)
        w.key(name).value(count);
    w.end_object();
}
template <class T> void put(JsonWriter& w, const OrNull<T>& v)
{
    if (v.value)
        put(w, *v.value);
    else
        w.null();
}
template <class T> void put(JsonWriter& w, const std::vector<T>& v)
{
    w.begin_array();
    for (const auto& item : v)
        put(w, item);
    w.end_array();
}

/// Reads `v` into `out`; false when `v` is not of its type. A nested record throws its own errors.
template <Record R> bool get(const JsonValue& v, R& out);

inline bool get(const JsonValue& v, std::uint64_t& out)
{
    if (v.kind != JsonValue::Kind::integer || v.integer < 0)
        return false;
    out = static_cast<std::uint64_t>(v.integer);
    return true;
}
inline bool get(const JsonValue& v, std::int64_t& out)
{
    if (v.kind != JsonValue::Kind::integer)
        return false;
    out = v.integer;
    return true;
}
inline bool get(const JsonValue& v, bool& out)
{
    if (v.kind != JsonValue::Kind::boolean)
        return false;
    out = v.boolean;
    return true;
}
inline bool get(const JsonValue& v, std::string& out)
{
    if (v.kind != JsonValue::Kind::string)
        return false;
    out = v.string;
    return true;
}
inline bool get(const JsonValue& v, HashHex& out)
{
    if (v.kind != JsonValue::Kind::string || !detail::is_hex(v.string, 64))
        return false;
    out.text = v.string;
    return true;
}
inline bool get(const JsonValue& v, AddressHex& out)
{
    if (v.kind != JsonValue::Kind::string || !detail::is_hex(v.string, 40))
        return false;
    out.text = v.string;
    return true;
}
inline bool get(const JsonValue& v, RobotNumber& out)
{
    if (v.kind != JsonValue::Kind::integer || v.integer < 0 || v.integer > 0xffffffffLL)
        return false;
    out.id = static_cast<std::uint32_t>(v.integer);
    return true;
}
inline bool get(const JsonValue& v, PlaceMm& out)
{
    if (v.kind != JsonValue::Kind::array || v.array.size() != 2 || v.array[0].kind != JsonValue::Kind::integer ||
        v.array[1].kind != JsonValue::Kind::integer)
        return false;
    out = {v.array[0].integer, v.array[1].integer};
    return true;
}
inline bool get(const JsonValue& v, Counts& out)
{
    if (v.kind != JsonValue::Kind::object)
        return false;
    out.items.clear();
    for (const auto& [name, count] : v.object)
        if (!get(count, out.items.emplace_back(name, 0).second))
            return false;
    return true;
}

// ---- the three passes over a record's fields ------------------------------------------------------

class Encoder {
public:
    explicit Encoder(JsonWriter& w) : m_w(w) {}
    template <class T> void required(std::string_view key, const T& v) { put(m_w.key(key), v); }
    template <class T> void optional(std::string_view key, const std::optional<T>& v)
    {
        if (v)
            put(m_w.key(key), *v);
    }
    template <class T> void listed(std::string_view key, const T& v)
    {
        if (!v.empty())
            put(m_w.key(key), v);
    }

private:
    JsonWriter& m_w;
};

class Decoder {
public:
    Decoder(const JsonValue& object, const char* where) : m_object(object), m_where(where) {}
    template <class T> void required(std::string_view key, T& out)
    {
        const JsonValue* v = m_object.find(key);
        if (!v)
            throw RecordError(std::string(m_where) + " has no " + detail::quoted(key));
        read(key, *v, out);
    }
    template <class T> void optional(std::string_view key, std::optional<T>& out)
    {
        out.reset();
        if (const JsonValue* v = m_object.find(key))
            read(key, *v, out.emplace());
    }
    template <class T> void listed(std::string_view key, T& out)
    {
        out = T{};
        if (const JsonValue* v = m_object.find(key))
            read(key, *v, out);
    }

private:
    template <class T> static void read(std::string_view key, const JsonValue& v, T& out)
    {
        if (!get(v, out))
            throw RecordError(detail::quoted(key) + " must be " + detail::one<T>());
    }
    template <class T> static void read(std::string_view key, const JsonValue& v, OrNull<T>& out)
    {
        out.value.reset();
        if (v.kind == JsonValue::Kind::null)
            return;
        if (!get(v, out.value.emplace()))
            throw RecordError(detail::quoted(key) + " must be " + detail::one<T>() + " or null");
    }
    template <class T> static void read(std::string_view key, const JsonValue& v, std::vector<T>& out)
    {
        if (v.kind != JsonValue::Kind::array)
            throw RecordError(detail::quoted(key) + " must be an array");
        out.clear();
        for (const JsonValue& e : v.array)
            if (!get(e, out.emplace_back()))
                throw RecordError(detail::quoted(key) + " must hold " + detail::many<T>());
    }

    const JsonValue& m_object;
    const char* m_where;
};

/// One field of a record as the schema export lists it.
struct FieldInfo {
    std::string key;
    std::string type;              ///< "a block hash (64 lowercase hex digits)", "an array of ...", ...
    std::string presence;          ///< "always", "when set", "when not empty"
    std::vector<FieldInfo> fields; ///< a record's (or a list of records'): its own fields
};

template <Record R> std::vector<FieldInfo> describe();

class Describer {
public:
    template <class T> void required(std::string_view key, const T&) { add<T>(key, "always"); }
    template <class T> void optional(std::string_view key, const std::optional<T>&) { add<T>(key, "when set"); }
    template <class T> void listed(std::string_view key, const T&) { add<T>(key, "when not empty"); }
    std::vector<FieldInfo> fields;

private:
    template <class T> struct Type {
        static std::string text() { return detail::one<T>(); }
        static std::vector<FieldInfo> nested()
        {
            if constexpr (Record<T>)
                return describe<T>();
            else
                return {};
        }
    };
    template <class T> struct Type<OrNull<T>> {
        static std::string text() { return detail::one<T>() + " or null"; }
        static std::vector<FieldInfo> nested() { return Type<T>::nested(); }
    };
    template <class T> struct Type<std::vector<T>> {
        static std::string text() { return "an array of " + detail::many<T>(); }
        static std::vector<FieldInfo> nested() { return Type<T>::nested(); }
    };
    template <class T> void add(std::string_view key, const char* presence)
    {
        fields.push_back({std::string(key), Type<T>::text(), presence, Type<T>::nested()});
    }
};

/// The fields as JSON: [{"key", "type", "presence"[, "fields"]}, ...].
inline void put_schema(JsonWriter& w, const std::vector<FieldInfo>& fields)
{
    w.begin_array();
    for (const FieldInfo& f : fields) {
        w.begin_object().key("key").value(f.key).key("type").value(f.type).key("presence").value(f.presence);
        if (!f.fields.empty())
            put_schema(w.key("fields"), f.fields);
        w.end_object();
    }
    w.end_array();
}

// ---- records ------------------------------------------------------------------------------------

template <Record R> void put(JsonWriter& w, const R& r)
{
    w.begin_object();
    Encoder e(w);
    R::fields(r, e);
    w.end_object();
}

template <Record R> bool get(const JsonValue& v, R& out)
{
    if (v.kind != JsonValue::Kind::object)
        return false;
    Decoder d(v, R::where);
    R::fields(out, d);
    return true;
}

/// The record as one line of its file.
template <Record R> std::string encode(const R& r)
{
    JsonWriter w;
    put(w, r);
    return w.str();
}

/// A record from a parsed line; throws RecordError.
template <Record R> R decode(const JsonValue& v)
{
    R out;
    if (!get(v, out))
        throw RecordError(std::string(R::where) + " must be a JSON object");
    return out;
}

/// The record's fields, in the order they are written.
template <Record R> std::vector<FieldInfo> describe()
{
    Describer d;
    R r;
    R::fields(r, d);
    return d.fields;
}

} // namespace swarm::record
