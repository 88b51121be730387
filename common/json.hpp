#pragma once
// Just enough JSON for the run logs (one object per line) and result.json; the project has no
// JSON dependency and the logs are flat.
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace swarm {

/// A parsed JSON value; integers are kept exact apart from other numbers.
struct JsonValue {
    enum class Kind { null, boolean, integer, number, string, array, object };
    Kind kind = Kind::null;
    bool boolean = false;
    std::int64_t integer = 0;
    double number = 0.0;
    std::string string;
    std::vector<JsonValue> array;
    std::vector<std::pair<std::string, JsonValue>> object;

    /// The member `key` of an object, or nullptr.
    const JsonValue* find(std::string_view key) const;
};

/// A parse error; `what()` reads "<column N>: <reason>".
class JsonError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// One JSON document (surrounding whitespace allowed); throws JsonError.
JsonValue parse_json(std::string_view text);

/// Builds JSON text; the caller keeps keys and values in order.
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
    JsonWriter& value(std::uint64_t number);
    JsonWriter& value(double number);
    JsonWriter& null();
    template <typename T> JsonWriter& value(const std::optional<T>& v) { return v ? value(*v) : null(); }
    const std::string& str() const { return m_out; }

private:
    void separate();
    std::string m_out;
    std::vector<bool> m_first; // per open container: no element written yet
    bool m_after_key = false;
};

} // namespace swarm
