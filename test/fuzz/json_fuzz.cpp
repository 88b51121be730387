// Fuzz target: the one JSON codec (common/json). Invariants (json.hpp):
// - parse_json gives a value or throws JsonError "column N: reason", N within the text (or one
//   past its end); nothing else escapes;
// - what it parses, JsonWriter writes as text that parses back to the same value (an integer
//   stays an integer, a double the same double, strings byte for byte; a whole double may come
//   back as an integer of the same value), and from that second reading on, writing and reading
//   are a fixed point.
#include "fuzz_check.hpp"

#include "common/json.hpp"

#include <cstdint>
#include <exception>
#include <string>
#include <string_view>

namespace swarm::fuzz {
namespace {

std::string text_of(const JsonValue& v)
{
    JsonWriter out;
    out.value(v);
    return out.str();
}

// Equal as the files' readers see them: a double that is a whole number may come back as an
// integer (the writer prints 1e5 as 100000), with the same value.
bool same(const JsonValue& a, const JsonValue& b)
{
    const bool numeric_a = a.kind == JsonValue::Kind::integer || a.kind == JsonValue::Kind::number;
    const bool numeric_b = b.kind == JsonValue::Kind::integer || b.kind == JsonValue::Kind::number;
    if (numeric_a && numeric_b) {
        if (a.kind == JsonValue::Kind::integer && b.kind == JsonValue::Kind::integer)
            return a.integer == b.integer;
        if (a.kind == JsonValue::Kind::integer)
            return false; // an integer is written as one
        return a.number == b.number;
    }
    if (a.kind != b.kind)
        return false;
    switch (a.kind) {
    case JsonValue::Kind::null: return true;
    case JsonValue::Kind::boolean: return a.boolean == b.boolean;
    case JsonValue::Kind::string: return a.string == b.string;
    case JsonValue::Kind::array:
        if (a.array.size() != b.array.size())
            return false;
        for (std::size_t i = 0; i < a.array.size(); ++i)
            if (!same(a.array[i], b.array[i]))
                return false;
        return true;
    case JsonValue::Kind::object:
        if (a.object.size() != b.object.size())
            return false;
        for (std::size_t i = 0; i < a.object.size(); ++i)
            if (a.object[i].first != b.object[i].first || !same(a.object[i].second, b.object[i].second))
                return false;
        return true;
    default: return false;
    }
}

} // namespace
} // namespace swarm::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    using namespace swarm;
    using namespace swarm::fuzz;
    const std::string_view text = as_text(data, size);
    JsonValue v;
    try {
        v = parse_json(text);
    } catch (const JsonError& e) {
        const std::string message = e.what();
        require(message.rfind("column ", 0) == 0, "a JsonError starts with its column");
        const std::size_t end = message.find(": ", 7);
        require(end != std::string::npos && end > 7 && end + 2 < message.size(), "a JsonError gives a reason");
        const std::string column = message.substr(7, end - 7);
        require(column.find_first_not_of("0123456789") == std::string::npos, "a JsonError's column is a number");
        const auto n = std::stoull(column.substr(0, 12));
        require(n >= 1 && n <= text.size() + 1, "a JsonError's column is within the text");
        return 0;
    } catch (const std::exception& e) {
        require(false, std::string("only JsonError escapes parse_json, got: ") + e.what());
    }
    std::string written;
    try {
        written = text_of(v);
    } catch (const std::exception& e) {
        require(false, std::string("JsonWriter writes every parsed value, got: ") + e.what());
    }
    JsonValue again;
    try {
        again = parse_json(written);
    } catch (const JsonError& e) {
        require(false, std::string("what JsonWriter writes parses, got: ") + e.what() + " in " + written);
    }
    require(same(v, again), "parse(write(parse(text))) == parse(text)");
    // Written once more, the text is final: only the first write may normalise (a whole double
    // such as -0.0 or 1e5 is written as an integer, "-0" and "100000", and reads back as one).
    const std::string twice = text_of(again);
    require(text_of(parse_json(twice)) == twice, "writing what was read back is a fixed point");
    return 0;
}
