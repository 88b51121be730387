#pragma once
// The one JSON codec of the run's files: the event lines, the fire log, the world summary, the
// nodes' traffic stats and result.json are all written by JsonWriter and read by parse_json. The project has no JSON
// dependency and the files are small and flat.
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace swarm {

/// A parsed JSON value. An integer that fits int64 is kept exact (kind integer, with `number` set
/// too, so 3 reads as 3.0 where a number is wanted); any other number is a double.
struct JsonValue {
    enum class Kind { null, boolean, integer, number, string, array, object };
    Kind kind = Kind::null;
    bool boolean = false;
    std::int64_t integer = 0;
    double number = 0.0;
    std::string string;
    std::vector<JsonValue> array;
    std::vector<std::pair<std::string, JsonValue>> object;

    /// User-provided, not defaulted: with libstdc++, clang cannot decide whether a defaulted one
    /// exists while std::pair<std::string, JsonValue> is still incomplete (the fuzz build).
    JsonValue() noexcept {}

    /// The member `key` of an object, or nullptr.
    const JsonValue* find(std::string_view key) const;
};

/// A parse error; `what()` reads "column N: <reason>" (N counts bytes from 1).
class JsonError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// One JSON document (surrounding whitespace allowed); \u escapes become UTF-8. Throws JsonError.
JsonValue parse_json(std::string_view text);

/// Builds JSON text; the caller keeps keys and values in order. Misuse (a value without its key
/// in an object, a key outside one, an unmatched end) throws std::logic_error: it is a bug in the
/// caller, and half-written JSON would otherwise reach a file.
class JsonWriter {
public:
    JsonWriter& begin_object();
    JsonWriter& end_object();
    JsonWriter& begin_array();
    JsonWriter& end_array();
    JsonWriter& key(std::string_view name);
    JsonWriter& value(std::string_view text);
    JsonWriter& value(const char* text) { return value(std::string_view(text)); }
    JsonWriter& value(bool flag);
    JsonWriter& value(std::int64_t number);
    JsonWriter& value(int number) { return value(static_cast<std::int64_t>(number)); }
    JsonWriter& value(unsigned number) { return value(static_cast<std::uint64_t>(number)); }
    JsonWriter& value(std::uint64_t number);
    /// The shortest text that reads back as the same double (12.3 stays 12.3); null if not finite.
    JsonWriter& value(double number);
    /// `precision` significant digits, as printf's %g (and an ostream's default) writes them:
    /// 12.345678 at 6 is 12.3457. For files whose format predates the codec; null if not finite.
    JsonWriter& value(double number, int precision);
    JsonWriter& null();
    /// A parsed value written back, every member and element in its order.
    JsonWriter& value(const JsonValue& v);
    template <typename T> JsonWriter& value(const std::optional<T>& v) { return v ? value(*v) : null(); }
    /// An array of `items`, each written by value().
    template <typename Range> JsonWriter& array(const Range& items)
    {
        begin_array();
        for (const auto& item : items)
            value(item);
        return end_array();
    }
    /// The document; throws std::logic_error while an object or array is still open, so that
    /// half-written JSON never reaches a file.
    const std::string& str() const;

private:
    struct Open {
        bool object;
        bool first; // no element written yet
    };
    void separate();
    void close(bool object);
    void append_string(std::string_view text);
    std::string m_out;
    std::vector<Open> m_open;
    bool m_after_key = false;
};

} // namespace swarm
